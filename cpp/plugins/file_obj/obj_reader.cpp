#include <cmath>
#include <cstring>

#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/mapped_file.h"
#include "openflipper/plugins/file_common/mesh_result.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/text_encoding.h"
#include "openflipper/plugins/file_obj/obj_io.h"

namespace of::io {

namespace {

constexpr int32_t kUnset = -1;
constexpr int32_t kConflict = -2;

class ObjParser {
public:
    explicit ObjParser(const MappedFile& f) : path_(f.path()), begin_(f.data()), end_(f.end()) {}

    MeshArrays parse() {
        const char* p = begin_ + check_text_encoding(path_, begin_, f_size());
        reserve(p);
        while (p < end_) {
            const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end_ - p)));
            if (!eol) eol = end_;
            p = skip_blanks(p, eol);
            if (p < eol) line(p, eol);
            p = eol < end_ ? eol + 1 : end_;
        }
        return finish();
    }

private:
    // Each line holds at most one vertex or face: reserving by the line
    // count avoids regrowing (the unused part is never touched).
    void reserve(const char* p) {
        size_t lines = 1;
        while ((p = static_cast<const char*>(std::memchr(p, '\n', size_t(end_ - p))))) ++lines, ++p;
        a_.points.reserve(3 * lines);
        a_.face_offsets.reserve(lines + 1);
        a_.face_indices.reserve(3 * lines);
    }

    size_t f_size() const { return size_t(end_ - begin_); }
    [[noreturn]] void fail(const char* at, const std::string& what) const { fail_at_line(path_, begin_, at, what); }

    void line(const char* p, const char* eol) {
        const char* k = p;
        while (k < eol && !is_blank(*k) && *k != '#') ++k;
        const size_t len = size_t(k - p);
        if (len == 1 && p[0] == 'v') return vertex(k, eol);
        if (len == 1 && p[0] == 'f') return face(k, eol);
        if (len == 2 && p[0] == 'v' && p[1] == 't') return texcoord(k, eol);
        if (len == 2 && p[0] == 'v' && p[1] == 'n') return normal(k, eol);
        // Comments, groups, objects, materials, smoothing groups, lines,
        // points and free-form statements carry nothing a mesh needs.
    }

    // Parses up to max reals into out; returns how many.
    int reals(const char*& p, const char* eol, double* out, int max) {
        int n = 0;
        for (;;) {
            p = skip_blanks(p, eol);
            if (p >= eol || *p == '#') return n;
            if (n == max) fail(p, "unexpected " + quote_token(p, eol) + " (too many numbers)");
            const char* q = parse_real(p, eol, out[n]);
            if (!q) fail(p, "invalid number " + quote_token(p, eol));
            p = q;
            ++n;
        }
    }

    void vertex(const char* p, const char* eol) {
        const char* start = p;
        double v[7];
        int n = reals(p, eol, v, 7);
        if (n < 3) fail(start, "vertex needs 3 coordinates, found " + std::to_string(n));
        a_.points.insert(a_.points.end(), v, v + 3);
        if (track_vt_) v_vt_.push_back(kUnset);
        if (track_vn_) v_vn_.push_back(kUnset);
        if (n >= 6) {  // x y z r g b [a]
            if (a_.vertex_colors.empty()) a_.vertex_colors.assign(4 * (a_.n_vertices() - 1), 1.0f);
            for (int k = 3; k < 6; ++k) a_.vertex_colors.push_back(std::isfinite(v[k]) ? float(v[k]) : 0.0f);
            a_.vertex_colors.push_back(n == 7 && std::isfinite(v[6]) ? float(v[6]) : 1.0f);
            for (int k = 3; k < n; ++k)
                if (v[k] > 1.0) colors_over_one_ = true;
        } else if (!a_.vertex_colors.empty()) {
            a_.vertex_colors.insert(a_.vertex_colors.end(), {1.0f, 1.0f, 1.0f, 1.0f});
        }
    }

    void texcoord(const char* p, const char* eol) {
        const char* start = p;
        double t[3];
        const int n = reals(p, eol, t, 3);
        if (n < 1) fail(start, "texture coordinate needs at least 1 number");
        vt_.push_back(float(t[0]));
        vt_.push_back(n > 1 ? float(t[1]) : 0.0f);
        if (!track_vt_) {
            track_vt_ = true;
            v_vt_.assign(a_.n_vertices(), kUnset);
            corner_vt_.assign(a_.face_indices.size(), kUnset);  // earlier faces' corners have none
        }
    }

    void normal(const char* p, const char* eol) {
        const char* start = p;
        double n[3];
        if (reals(p, eol, n, 3) != 3) fail(start, "normal needs 3 numbers");
        vn_.insert(vn_.end(), n, n + 3);
        if (!track_vn_) {
            track_vn_ = true;
            v_vn_.assign(a_.n_vertices(), kUnset);
        }
    }

    // Resolves a 1-based or negative OBJ index against count elements.
    int64_t resolve(int64_t i, size_t count, const char* at, const char* what) const {
        int64_t r = i > 0 ? i - 1 : int64_t(count) + i;
        if (i == 0 || r < 0 || r >= int64_t(count))
            fail(at, std::string(what) + " index " + std::to_string(i) + " out of range (" + std::to_string(count) +
                         " defined so far)");
        return r;
    }

    static void note(std::vector<int32_t>& per_vertex, int64_t v, int64_t value) {
        int32_t& s = per_vertex[size_t(v)];
        if (s == kUnset)
            s = int32_t(value);
        else if (s != value)
            s = kConflict;
    }

    void face(const char* p, const char* eol) {
        const char* start = p;
        const size_t first = a_.face_indices.size();
        const size_t nv = a_.n_vertices();
        for (;;) {
            p = skip_blanks(p, eol);
            if (p >= eol || *p == '#') break;
            const char* at = p;
            int64_t vi = 0, ti = 0, ni = 0;
            p = parse_int(p, eol, vi);
            if (!p) fail(at, "invalid face index " + quote_token(at, eol));
            const int64_t v = resolve(vi, nv, at, "vertex");
            if (p < eol && *p == '/') {
                ++p;
                if (p < eol && *p != '/' && !is_blank(*p)) {
                    p = parse_int(p, eol, ti);
                    if (!p) fail(at, "invalid texture index in " + quote_token(at, eol));
                    if (track_vt_) {
                        const int64_t t = resolve(ti, vt_.size() / 2, at, "texture coordinate");
                        note(v_vt_, v, t);
                        corner_vt_.push_back(int32_t(t));
                    }
                }
                if (p < eol && *p == '/') {
                    ++p;
                    if (p < eol && !is_blank(*p)) {
                        p = parse_int(p, eol, ni);
                        if (!p) fail(at, "invalid normal index in " + quote_token(at, eol));
                        if (track_vn_) note(v_vn_, v, resolve(ni, vn_.size() / 3, at, "normal"));
                    }
                }
            }
            if (p < eol && !is_blank(*p) && *p != '#') fail(at, "invalid face corner " + quote_token(at, eol));
            if (track_vt_ && ti == 0) v_vt_[size_t(v)] = kConflict, corner_vt_.push_back(kUnset);
            if (track_vn_ && ni == 0) v_vn_[size_t(v)] = kConflict;
            a_.face_indices.push_back(uint32_t(v));
        }
        const size_t corners = a_.face_indices.size() - first;
        if (corners < 3) {  // a point or a line written as a face: skipped
            a_.face_indices.resize(first);
            if (track_vt_) corner_vt_.resize(first);
            if (short_faces_++ == 0) first_short_ = start;
            return;
        }
        if (a_.face_offsets.empty()) a_.face_offsets.push_back(0);
        a_.face_offsets.push_back(uint32_t(a_.face_indices.size()));
    }

    // Per-vertex attribute from per-corner indices, when every vertex uses one.
    template <class T>
    static bool per_vertex(const std::vector<int32_t>& map, const std::vector<T>& values, int dim, std::vector<T>& out) {
        if (values.empty()) return false;
        for (int32_t m : map)
            if (m == kConflict) return false;
        out.assign(map.size() * size_t(dim), T(0));
        for (size_t v = 0; v < map.size(); ++v)
            if (map[v] >= 0)
                for (int k = 0; k < dim; ++k) out[v * size_t(dim) + size_t(k)] = values[size_t(map[v]) * size_t(dim) + size_t(k)];
        return true;
    }

    MeshArrays finish() {
        if (colors_over_one_)  // 0..255 integers rather than 0..1
            for (size_t i = 0; i < a_.vertex_colors.size(); ++i)
                if (i % 4 != 3) a_.vertex_colors[i] /= 255.0f;
        // One vt per vertex: vertex texcoords; else per corner (a seam): the
        // mesh keeps them per halfedge, so the seam does not cut the surface.
        if (track_vt_ && !per_vertex(v_vt_, vt_, 2, a_.vertex_texcoords) && !vt_.empty()) {
            a_.corner_texcoords.assign(2 * corner_vt_.size(), 0.0f);
            for (size_t k = 0; k < corner_vt_.size(); ++k)
                if (corner_vt_[k] >= 0)
                    for (size_t i = 0; i < 2; ++i) a_.corner_texcoords[2 * k + i] = vt_[2 * size_t(corner_vt_[k]) + i];
        }
        if (track_vn_) per_vertex(v_vn_, vn_, 3, a_.vertex_normals);
        if (short_faces_)
            Logger::instance().warning("file_obj", path_ + ":line " + std::to_string(line_number(begin_, first_short_)) +
                                                       ": " + std::to_string(short_faces_) +
                                                       " face(s) with fewer than 3 vertices skipped");
        return std::move(a_);
    }

    const std::string& path_;
    const char* begin_;
    const char* end_;
    MeshArrays a_;
    std::vector<float> vt_;
    std::vector<double> vn_;
    std::vector<int32_t> v_vt_, v_vn_;  // per vertex: the one vt/vn it uses, kUnset or kConflict
    std::vector<int32_t> corner_vt_;    // per face corner: its vt, or kUnset
    bool track_vt_ = false, track_vn_ = false, colors_over_one_ = false;
    size_t short_faces_ = 0;
    const char* first_short_ = nullptr;
};

}  // namespace

std::unique_ptr<DataObject> read_obj(const std::string& path, const FileOptions& opts) {
    MeshArrays a = ObjParser(MappedFile(path)).parse();  // the file is unmapped before the mesh is built
    return make_mesh_object(std::move(a), opts, path, "file_obj");
}

}  // namespace of::io
