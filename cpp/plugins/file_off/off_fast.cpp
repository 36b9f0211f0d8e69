#include "openflipper/plugins/file_off/off_fast.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "openflipper/plugins/file_common/face_runs.h"
#include "openflipper/plugins/file_common/fresh_pages.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/text_chunks.h"

namespace of::io::off {

namespace {

// The first character of the record on the line at p, or nullptr for a
// blank or comment line.
inline const char* record_at(const char* p, const char* end) {
    p = skip_blanks(p, end);
    return p < end && *p != '\n' && *p != '#' ? p : nullptr;
}

size_t count_records(const char* begin, const char* end) {
    size_t n = begin < end && record_at(begin, end);
    for_each_newline(begin, end, [&](const char* nl) {
        const char* q = nl + 1;
        if (q < end && unsigned(*q - '0') < 10u)  // the usual record start, without a look at blanks
            ++n;
        else
            n += q < end && record_at(q, end);
    });
    return n;
}

struct Run {
    const char* begin = nullptr;
    const char* end = nullptr;
    size_t records = 0, first = 0;  // its records, and those before it
    size_t v0 = 0, nv = 0;          // its vertices
    std::vector<float> colors, texcoords;  // empty or 4 / 2 per vertex of this run
    std::vector<float> face_colors;        // empty or 4 per face record of this run
    FaceRun* faces = nullptr;
    size_t short_faces = 0;
    bool colors_over_one = false, face_colors_over_one = false;
};

// One run's records; false where the front-to-back parser must decide.
class RunParser {
public:
    RunParser(const Layout& l, MeshArrays& a, Run& r, const char* file_end, const std::atomic<bool>& gave_up)
        : l_(l), a_(a), r_(r), end_(r.end), file_end_(file_end), gave_up_(gave_up) {}

    bool parse() {
        const char* p = r_.begin;
        size_t rec = r_.first;
        while (p < end_ && rec < l_.nv + l_.nf) {  // records after the last face are ignored
            if (const char* q = record_at(p, end_)) {
                if (gave_up_.load(std::memory_order_relaxed)) return false;  // another run did: no need to go on
                p = rec < l_.nv ? vertex(q, rec) : face(q);
                if (!p) return false;
                ++rec;
            }
            if (p < end_ && *p == '\n') {  // the usual end of a record
                ++p;
                continue;
            }
            const char* nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end_ - p)));
            p = nl ? nl + 1 : end_;
        }
        // The last run ends the file: it must have reached the last face.
        return r_.end != file_end_ || rec >= l_.nv + l_.nf;
    }

private:
    bool more(const char* p) const { return p < end_ && *p != '\n' && *p != '#'; }

    // n reals of the record, on its line.
    const char* reals(const char* p, double* out, int n) const {
        for (int k = 0; k < n; ++k) {
            p = skip_blanks(p, end_);
            if (!more(p) || !(p = parse_real(p, end_, out[k]))) return nullptr;
        }
        return p;
    }

    // The numbers left on the line (at most 8 kept), as the front-to-back
    // parser reads them; -1 for one that is not a number.
    int trailing(const char*& p, double* out) const {
        int n = 0;
        for (;;) {
            p = skip_blanks(p, end_);
            if (!more(p)) return n;
            double v;
            if (!(p = parse_real(p, end_, v))) return -1;
            if (n < 8) out[n] = v;
            ++n;
        }
    }

    // "x y z" and the line's end, single blanks, plain decimals: what
    // vertex() would read, without its tokenizer; nullptr for anything else.
    const char* plain_vertex(const char* p, double* out) const {
        if (l_.normals || end_ - p < 64) return nullptr;
        for (int k = 0; k < 3; ++k)
            if ((k && *p++ != ' ') || !(p = detail::parse_plain_decimal(p, end_, out[k]))) return nullptr;
        p += *p == '\r';
        return *p == '\n' ? p : nullptr;
    }

    // "n i1 .. in" (n >= 3) and the line's end, single blanks, indices of
    // up to 7 digits in range: what face() would read; nullptr for anything else.
    const char* plain_face(const char* p) {
        if (end_ - p < 64) return nullptr;
        FaceRun& out = *r_.faces;
        uint64_t n = 0;
        const int digits = detail::digit_run(detail::load8(p));
        if (digits != 1 || (n = uint64_t(*p - '0')) < 3 || p[1] != ' ') return nullptr;
        ++p;
        const size_t first = out.corners;
        for (uint64_t k = 0; k < n; ++k) {
            uint64_t i;
            const int d = detail::blank_then_index(p, end_, &i);
            if (d == 0 || i >= l_.nv) return out.drop_from(first), nullptr;
            out.push(uint32_t(i));
            p += 1 + d;
        }
        p += *p == '\r';
        if (*p != '\n') return out.drop_from(first), nullptr;
        out.end_face();
        return p;
    }

    const char* vertex(const char* p, size_t v) {
        if (const char* q = plain_vertex(p, a_.points.data() + 3 * v)) return q;
        if (!(p = reals(p, a_.points.data() + 3 * v, 3))) return nullptr;
        if (l_.normals && !(p = reals(p, a_.vertex_normals.data() + 3 * v, 3))) return nullptr;
        double extra[8];
        int n = trailing(p, extra);
        if (n < 0) return nullptr;
        const size_t i = v - r_.v0;
        if (l_.texcoords && n >= 2 && n <= 8) {  // the last two values
            if (r_.texcoords.empty()) r_.texcoords.resize(2 * r_.nv);
            r_.texcoords[2 * i] = float(extra[n - 2]);
            r_.texcoords[2 * i + 1] = float(extra[n - 1]);
            n -= 2;
        }
        if (n == 3 || n == 4) {
            if (r_.colors.empty()) r_.colors.assign(4 * r_.nv, 1.0f);
            store_color(&r_.colors[4 * i], extra, n, r_.colors_over_one);
        }
        return p;
    }

    const char* face(const char* p) {
        if (const char* q = plain_face(p)) return q;
        FaceRun& out = *r_.faces;
        int64_t n;
        if (!(p = parse_int_token(p, end_, n)) || n < 0) return nullptr;
        const size_t first = out.corners;
        for (int64_t k = 0; k < n; ++k) {
            p = skip_blanks(p, end_);
            int64_t i;
            if (!more(p) || !(p = parse_int_token(p, end_, i)) || i < 0 || uint64_t(i) >= l_.nv) return nullptr;
            out.push(uint32_t(i));
        }
        double extra[8];
        const int nc = trailing(p, extra);
        if (nc < 0) return nullptr;
        if (n < 3) {
            out.drop_from(first);
            ++r_.short_faces;
            return p;
        }
        out.end_face();
        if (nc == 3 || nc == 4) {
            if (r_.face_colors.empty()) r_.face_colors.assign(4 * out.lines, 1.0f);
            store_color(&r_.face_colors[4 * (out.faces - 1)], extra, nc, r_.face_colors_over_one);
        }
        return p;
    }

    const Layout& l_;
    MeshArrays& a_;
    Run& r_;
    const char* end_;
    const char* file_end_;
    const std::atomic<bool>& gave_up_;
};

}  // namespace

bool parse_body(const Layout& l, const char* body, const char* end, BodyResult& out) {
    const std::vector<const char*> cuts = line_cuts(body, end, text_chunk_count(size_t(end - body)));
    std::vector<Run> runs(cuts.size() - 1);
    // Records of each run but the last (which needs no count: it takes the rest).
    run_chunks_in_order(runs.size() - 1, [&](size_t c) { runs[c].records = count_records(cuts[c], cuts[c + 1]); });
    size_t records = 0;
    std::vector<FaceRun> face_runs(runs.size());
    const auto clip = [](size_t x, size_t lo, size_t hi) { return x < lo ? lo : x > hi ? hi : x; };
    for (size_t c = 0; c < runs.size(); ++c) {
        Run& r = runs[c];
        r.begin = cuts[c];
        r.end = cuts[c + 1];
        r.first = records;
        records = c + 1 < runs.size() ? records + r.records : l.nv + l.nf;
        r.v0 = clip(r.first, 0, l.nv);
        r.nv = clip(records, 0, l.nv) - r.v0;
        face_runs[c].lines = clip(records, l.nv, l.nv + l.nf) - clip(r.first, l.nv, l.nv + l.nf);
        r.faces = &face_runs[c];
    }

    MeshArrays& a = out.a;
    grow_points_fresh(a.points, l.nv);  // every vertex record writes its point
    if (l.normals) a.vertex_normals.resize(3 * l.nv);
    place_face_runs(face_runs, a);
    std::atomic<bool> gave_up{false};
    run_chunks_in_order(runs.size(), [&](size_t c) {
        if (!RunParser(l, a, runs[c], end, gave_up).parse()) gave_up = true;
    });
    if (gave_up) return false;

    out.facts = join_face_runs(face_runs, a);
    join_run_values(runs, &Run::colors, 4, 1.0f, [](const Run& r) { return r.nv; }, a.vertex_colors);
    join_run_values(runs, &Run::texcoords, 2, 0.0f, [](const Run& r) { return r.nv; }, a.vertex_texcoords);
    join_run_values(runs, &Run::face_colors, 4, 1.0f, [](const Run& r) { return r.faces->faces; }, a.face_colors);
    for (const Run& r : runs) {
        out.short_faces += r.short_faces;
        out.colors_over_one |= r.colors_over_one;
        out.face_colors_over_one |= r.face_colors_over_one;
    }
    return true;
}

}  // namespace of::io::off
