#include "openflipper/plugins/file_obj/obj_chunk.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/text_chunks.h"

namespace of::io::obj {

namespace {

// The statement keyword of the line at p: up to a blank, '#' or the line end.
inline Line classify(const char* p, const char* end, const char** keyword_end) {
    p = skip_blanks(p, end);
    const char* k = p;
    while (k < end && !is_blank(*k) && *k != '#' && *k != '\n') ++k;
    *keyword_end = k;
    if (k - p == 1) return p[0] == 'v' ? Line::V : p[0] == 'f' ? Line::F : Line::Other;
    if (k - p == 2 && p[0] == 'v') return p[1] == 't' ? Line::VT : p[1] == 'n' ? Line::VN : Line::Other;
    return Line::Other;
}

// Resolved per-vertex attribute index; the final state (one value, or
// kConflict) does not depend on the order in which runs note theirs.
void note(int32_t& slot, int32_t value) {
    std::atomic_ref<int32_t> s(slot);
    int32_t cur = s.load(std::memory_order_relaxed);
    while (cur != value && cur != kConflict)
        if (s.compare_exchange_weak(cur, cur == kUnset ? value : kConflict, std::memory_order_relaxed)) return;
}
void conflict(int32_t& slot) { std::atomic_ref<int32_t>(slot).store(kConflict, std::memory_order_relaxed); }

class ChunkParser {
public:
    ChunkParser(const Shared& s, Chunk& c) : s_(s), c_(c), end_(c.end) {}

    void parse() {
        Chunk& c = c_;
        c.tracking_vt = c.before.vt > 0;
        const char* p = c.begin;
        while (p < end_) {
            if (end_ - p >= 64 && p[1] == ' ') {  // the common lines, without the general tokenizer
                const char* q = p[0] == 'v' ? plain_vertex(p + 1) : p[0] == 'f' ? plain_face(p + 1) : nullptr;
                if (q) {
                    p = q;
                    continue;
                }
            }
            const char* k;
            switch (classify(p, end_, &k)) {
            case Line::V: p = vertex(k); break;
            case Line::F: p = face(k); break;
            case Line::VT: p = texcoord(k); break;
            case Line::VN: p = normal(k); break;
            // Comments, groups, objects, materials, smoothing groups, lines,
            // points and free-form statements carry nothing a mesh needs.
            case Line::Other: p = k; break;
            }
            p = next_line(p);
        }
        if (nv_ != c.lines.v || c.vt.size() != 2 * c.lines.vt || c.vn.size() != 3 * c.lines.vn)
            throw std::logic_error("OBJ reader: counting and parsing passes disagree");
    }

private:
    // p < eol of the line-based parser: more of the current line at p.
    bool more(const char* p) const { return p < end_ && *p != '\n'; }
    const char* next_line(const char* p) const {
        if (p < end_ && *p == '\n') return p + 1;
        const char* nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end_ - p)));
        return nl ? nl + 1 : end_;
    }
    [[noreturn]] void fail(const char* at, const std::string& what) const { fail_at_line(s_.path, s_.text, at, what); }

    // Parses up to max reals into out; returns how many.
    int reals(const char*& p, double* out, int max) const {
        int n = 0;
        for (;;) {
            p = skip_blanks(p, end_);
            if (!more(p) || *p == '#') return n;
            if (n == max) fail(p, "unexpected " + quote_token(p, end_) + " (too many numbers)");
            const char* q = parse_real(p, end_, out[n]);
            if (!q) fail(p, "invalid number " + quote_token(p, end_));
            p = q;
            ++n;
        }
    }

    const char* vertex(const char* p) {
        const char* start = p;
        double v[7];
        const int n = reals(p, v, 7);
        if (n < 3) fail(start, "vertex needs 3 coordinates, found " + std::to_string(n));
        if (nv_ == c_.lines.v) throw std::logic_error("OBJ reader: more vertices than counted");
        std::memcpy(s_.points + 3 * (c_.before.v + nv_), v, 3 * sizeof(double));
        ++nv_;
        std::vector<float>& colors = c_.colors;
        if (n >= 6) {  // x y z r g b [a]
            if (colors.empty()) colors.assign(4 * (nv_ - 1), 1.0f);
            for (int k = 3; k < 6; ++k) colors.push_back(std::isfinite(v[k]) ? float(v[k]) : 0.0f);
            colors.push_back(n == 7 && std::isfinite(v[6]) ? float(v[6]) : 1.0f);
            for (int k = 3; k < n; ++k)
                if (v[k] > 1.0) c_.colors_over_one = true;
        } else if (!colors.empty()) {
            colors.insert(colors.end(), {1.0f, 1.0f, 1.0f, 1.0f});
        }
        return p;
    }

    // " x y z" and the line's end, single blanks, plain decimals: read the
    // way vertex() would; nullptr for anything else (vertex() then reads it).
    const char* plain_vertex(const char* p) {
        double v[3];
        for (double& x : v)
            if (*p != ' ' || !(p = detail::parse_plain_decimal(p + 1, end_, x))) return nullptr;
        p += *p == '\r';
        if (*p != '\n' || nv_ == c_.lines.v || !c_.colors.empty()) return nullptr;
        std::memcpy(s_.points + 3 * (c_.before.v + nv_), v, sizeof v);
        ++nv_;
        return p + 1;
    }

    // " a b c ..." and the line's end: at least 3 positive indices (up to
    // 7 digits) in range, single blanks, nothing per corner to note: read
    // the way face() would; nullptr for anything else (face() then reads it).
    const char* plain_face(const char* p) {
        if (c_.tracking_vt || c_.before.vn + c_.vn.size() > 0) return nullptr;
        FaceRun& out = *c_.faces;
        const size_t first = out.corners, nv = c_.before.v + nv_;
        for (uint64_t i; const int n = detail::blank_then_index(p, end_, &i);) {
            if (i == 0 || i > nv) break;
            out.push(uint32_t(i - 1));
            p += 1 + n;
        }
        p += *p == '\r';
        if (*p != '\n' || out.corners - first < 3) {
            out.drop_from(first);
            return nullptr;
        }
        out.end_face();
        return p + 1;
    }

    const char* texcoord(const char* p) {
        const char* start = p;
        double t[3];
        const int n = reals(p, t, 3);
        if (n < 1) fail(start, "texture coordinate needs at least 1 number");
        c_.vt.push_back(float(t[0]));
        c_.vt.push_back(n > 1 ? float(t[1]) : 0.0f);
        if (!c_.tracking_vt) {
            c_.tracking_vt = true;
            c_.corner_vt.assign(c_.faces->corners, kUnset);  // earlier faces' corners have none
        }
        return p;
    }

    const char* normal(const char* p) {
        const char* start = p;
        double n[3];
        if (reals(p, n, 3) != 3) fail(start, "normal needs 3 numbers");
        c_.vn.insert(c_.vn.end(), n, n + 3);
        return p;
    }

    // Resolves a 1-based or negative OBJ index against count elements.
    int64_t resolve(int64_t i, size_t count, const char* at, const char* what) const {
        const int64_t r = i > 0 ? i - 1 : int64_t(count) + i;
        if (i == 0 || r < 0 || r >= int64_t(count))
            fail(at, std::string(what) + " index " + std::to_string(i) + " out of range (" + std::to_string(count) +
                         " defined so far)");
        return r;
    }

    const char* face(const char* p) {
        const char* start = p;
        Chunk& c = c_;
        FaceRun& out = *c.faces;
        const size_t first = out.corners;
        const size_t nv = c.before.v + nv_;
        const size_t nvt = c.before.vt + c.vt.size() / 2;
        const size_t nvn = c.before.vn + c.vn.size() / 3;
        const bool track_vt = c.tracking_vt, track_vn = nvn > 0;
        for (;;) {
            p = skip_blanks(p, end_);
            if (!more(p) || *p == '#') break;
            const char* at = p;
            int64_t vi = 0, ti = 0, ni = 0;
            p = parse_int(p, end_, vi);
            if (!p) fail(at, "invalid face index " + quote_token(at, end_));
            const int64_t v = resolve(vi, nv, at, "vertex");
            if (more(p) && *p == '/') {
                ++p;
                if (more(p) && *p != '/' && !is_blank(*p)) {
                    p = parse_int(p, end_, ti);
                    if (!p) fail(at, "invalid texture index in " + quote_token(at, end_));
                    if (track_vt) {
                        const int64_t t = resolve(ti, nvt, at, "texture coordinate");
                        note(s_.v_vt[v], int32_t(t));
                        c.corner_vt.push_back(int32_t(t));
                    }
                }
                if (more(p) && *p == '/') {
                    ++p;
                    if (more(p) && !is_blank(*p)) {
                        p = parse_int(p, end_, ni);
                        if (!p) fail(at, "invalid normal index in " + quote_token(at, end_));
                        if (track_vn) note(s_.v_vn[v], int32_t(resolve(ni, nvn, at, "normal")));
                    }
                }
            }
            if (more(p) && !is_blank(*p) && *p != '#') fail(at, "invalid face corner " + quote_token(at, end_));
            if (track_vt && ti == 0) conflict(s_.v_vt[v]), c.corner_vt.push_back(kUnset);
            if (track_vn && ni == 0) conflict(s_.v_vn[v]);
            out.push(uint32_t(v));
        }
        if (out.corners - first < 3) {  // a point or a line written as a face: skipped
            out.drop_from(first);
            if (track_vt) c.corner_vt.resize(first);
            if (c.short_faces++ == 0) c.first_short = start;
            return p;
        }
        out.end_face();
        return p;
    }

    const Shared& s_;
    Chunk& c_;
    const char* end_;
    size_t nv_ = 0;  // vertices of this run so far
};

}  // namespace

void Counts::add(Line k) {
    switch (k) {
    case Line::V: ++v; break;
    case Line::VT: ++vt; break;
    case Line::VN: ++vn; break;
    case Line::F: ++f; break;
    case Line::Other: break;
    }
}

Counts& Counts::operator+=(const Counts& o) {
    v += o.v, vt += o.vt, vn += o.vn, f += o.f;
    return *this;
}

Counts count_lines(const char* begin, const char* end) {
    Counts n;
    const char* k;
    if (begin < end) n.add(classify(begin, end, &k));
    for_each_newline(begin, end, [&](const char* nl) {
        const char* q = nl + 1;
        // "v " and "f " without a look at the rest; anything else exactly.
        if (end - q >= 2 && q[1] == ' ' && (q[0] == 'v' || q[0] == 'f'))
            ++(q[0] == 'v' ? n.v : n.f);
        else if (q < end)
            n.add(classify(q, end, &k));
    });
    return n;
}

void parse_chunk(const Shared& shared, Chunk& chunk) { ChunkParser(shared, chunk).parse(); }

}  // namespace of::io::obj
