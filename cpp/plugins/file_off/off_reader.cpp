#include <cmath>
#include <cstring>
#include <optional>

#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_common/mesh_result.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/plausible_count.h"
#include "openflipper/plugins/file_common/text_encoding.h"
#include "openflipper/plugins/file_off/off_fast.h"
#include "openflipper/plugins/file_off/off_io.h"

namespace of::io {

namespace {

class OffParser {
public:
    explicit OffParser(const InputFile& f) : path_(f.path()), begin_(f.data()), end_(f.end()) {}

    // What the parallel records found of the faces (after parse).
    const std::optional<FaceFacts>& face_facts() const { return facts_; }
    size_t short_faces() const { return short_faces_; }

    MeshArrays parse() {
        p_ = begin_ + check_text_encoding(path_, begin_, size_t(end_ - begin_));
        header();
        if (!fast_body()) {
            vertices();
            faces();
        }
        if (colors_over_one_) scale_colors(a_.vertex_colors);
        if (face_colors_over_one_) scale_colors(a_.face_colors);
        if (short_faces_)
            Logger::instance().warning("file_off", path_ + ": " + std::to_string(short_faces_) +
                                                       " face(s) with fewer than 3 vertices skipped");
        return std::move(a_);
    }

private:
    [[noreturn]] void fail(const char* at, const std::string& what) const { fail_at_line(path_, begin_, at, what); }

    const char* next() { return p_ = skip_space_and_comments(p_, end_); }

    int64_t integer(const char* what) {
        next();
        if (p_ >= end_) fail(p_, std::string("unexpected end of file, expected ") + what);
        int64_t v;
        const char* q = parse_int_token(p_, end_, v);
        if (!q) fail(p_, std::string("expected ") + what + ", found " + quote_token(p_, end_));
        p_ = q;
        return v;
    }

    double real(const char* what) {
        next();
        if (p_ >= end_) fail(p_, std::string("unexpected end of file, expected ") + what);
        double v;
        const char* q = parse_real(p_, end_, v);
        if (!q) fail(p_, std::string("expected ") + what + ", found " + quote_token(p_, end_));
        p_ = q;
        return v;
    }

    // Numbers left on the current line (colors after a record); returns how many (at most 8 kept).
    int trailing(double* out) {
        int n = 0;
        for (;;) {
            p_ = skip_blanks(p_, end_);
            if (p_ >= end_ || *p_ == '\n' || *p_ == '#') return n;
            double v;
            const char* q = parse_real(p_, end_, v);
            if (!q) fail(p_, "unexpected " + quote_token(p_, end_));
            p_ = q;
            if (n < 8) out[n] = v;
            ++n;
        }
    }

    void header() {
        next();
        const char* kw = p_;
        while (p_ < end_ && std::strchr("STCN4n", *p_) && *p_) ++p_;
        const std::string prefix(kw, p_);
        if (size_t(end_ - p_) < 3 || std::memcmp(p_, "OFF", 3) != 0) fail(kw, "not an OFF file (no OFF header)");
        p_ += 3;
        if (prefix.find('4') != std::string::npos || prefix.find('n') != std::string::npos)
            fail(kw, "4D / n-dimensional OFF is not supported");
        normals_ = prefix.find('N') != std::string::npos;
        texcoords_ = prefix.find("ST") != std::string::npos;
        const char* after = skip_blanks(p_, end_);
        if (size_t(end_ - after) >= 6 && std::memcmp(after, "BINARY", 6) == 0) fail(after, "binary OFF is not supported");
        const char* at = next();
        const int64_t nv = integer("vertex count");
        const int64_t nf = integer("face count");
        const char* eol = skip_blanks(p_, end_);
        if (eol < end_ && *eol != '\n' && *eol != '#') integer("edge count");  // optional, ignored
        if (nv < 0 || nf < 0) fail(at, "negative vertex or face count");
        // Each vertex takes at least 6 bytes ("0 0 0\n"), each face at least 8 ("3 0 1 2\n").
        const size_t left = size_t(end_ - p_);
        if (uint64_t(nv) > UINT32_MAX || !plausible_count(uint64_t(nv), left, 6) ||
            !plausible_count(uint64_t(nf), left - size_t(nv) * 6, 8))
            fail(at, "header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                         " faces, more than the " + std::to_string(left) + " remaining bytes can hold");
        nv_ = size_t(nv);
        nf_ = size_t(nf);
    }

    // The records in parallel when the header line ends there and the body
    // has one record per line (off_fast.h); false leaves a_ untouched.
    bool fast_body() {
        const char* p = skip_blanks(p_, end_);
        if (p < end_ && *p == '#') p = static_cast<const char*>(std::memchr(p, '\n', size_t(end_ - p)));
        if (!p || p == end_) return false;  // nothing after the header: no records to parse
        if (*p != '\n') return false;
        off::BodyResult r;
        if (!off::parse_body({nv_, nf_, normals_, texcoords_}, p + 1, end_, r)) return false;
        a_ = std::move(r.a);
        facts_ = r.facts;
        short_faces_ = r.short_faces;
        colors_over_one_ = r.colors_over_one;
        face_colors_over_one_ = r.face_colors_over_one;
        return true;
    }

    void vertices() {
        a_.points.resize(3 * nv_);
        if (normals_) a_.vertex_normals.resize(3 * nv_);
        double extra[8];
        for (size_t v = 0; v < nv_; ++v) {
            for (int k = 0; k < 3; ++k) a_.points[3 * v + size_t(k)] = real("vertex coordinate");
            if (normals_)
                for (int k = 0; k < 3; ++k) a_.vertex_normals[3 * v + size_t(k)] = real("vertex normal");
            int n = trailing(extra);
            if (texcoords_ && n >= 2 && n <= 8) {  // the last two values, when trailing() kept them
                if (a_.vertex_texcoords.empty()) a_.vertex_texcoords.resize(2 * nv_);
                a_.vertex_texcoords[2 * v] = float(extra[n - 2]);
                a_.vertex_texcoords[2 * v + 1] = float(extra[n - 1]);
                n -= 2;
            }
            if (n == 3 || n == 4) {
                if (a_.vertex_colors.empty()) a_.vertex_colors.assign(4 * nv_, 1.0f);
                off::store_color(&a_.vertex_colors[4 * v], extra, n, colors_over_one_);
            }
        }
    }

    static void scale_colors(std::vector<float>& c) {
        for (size_t i = 0; i < c.size(); ++i)
            if (i % 4 != 3 || c[i] > 1.0f) c[i] /= 255.0f;
    }

    void faces() {
        a_.face_offsets.reserve(nf_ + 1);
        a_.face_indices.reserve(plausible_reserve(3 * nf_, size_t(end_ - p_), 2));
        a_.face_offsets.push_back(0);
        double extra[8];
        for (size_t f = 0; f < nf_; ++f) {
            const char* at = next();
            const int64_t n = integer("face vertex count");
            if (n < 0 || !plausible_count(uint64_t(n), size_t(end_ - p_), 2))
                fail(at, "invalid face vertex count " + std::to_string(n));
            const size_t first = a_.face_indices.size();
            for (int64_t k = 0; k < n; ++k) {
                const int64_t i = integer("vertex index");
                if (i < 0 || uint64_t(i) >= nv_)
                    fail(p_, "vertex index " + std::to_string(i) + " out of range (" + std::to_string(nv_) + " vertices)");
                a_.face_indices.push_back(uint32_t(i));
            }
            const int nc = trailing(extra);
            if (n < 3) {
                a_.face_indices.resize(first);
                ++short_faces_;
                continue;
            }
            a_.face_offsets.push_back(uint32_t(a_.face_indices.size()));
            if (nc == 3 || nc == 4) {
                if (a_.face_colors.empty()) a_.face_colors.assign(4 * nf_, 1.0f);
                off::store_color(&a_.face_colors[4 * (a_.face_offsets.size() - 2)], extra, nc, face_colors_over_one_);
            }
        }
        if (!a_.face_colors.empty()) a_.face_colors.resize(4 * a_.n_faces());
        if (a_.face_offsets.size() == 1) a_.face_offsets.clear();
    }

    const std::string& path_;
    const char* begin_;
    const char* end_;
    const char* p_ = nullptr;
    size_t nv_ = 0, nf_ = 0, short_faces_ = 0;
    bool normals_ = false, texcoords_ = false, colors_over_one_ = false, face_colors_over_one_ = false;
    MeshArrays a_;
    std::optional<FaceFacts> facts_;  // from the parallel records
};

}  // namespace

std::unique_ptr<DataObject> read_off(const std::string& path, const FileOptions& opts) {
    return read_file_mesh<OffParser>(path, opts, "file_off");
}

}  // namespace of::io
