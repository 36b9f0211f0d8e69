// ASCII PLY bodies: whitespace-separated numbers, one row after another
// (rows are usually lines, but line breaks are not required).
#include <cmath>

#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/plausible_count.h"
#include "openflipper/plugins/file_ply/ply_elements.h"

namespace of::io {

namespace {

class AsciiBody {
public:
    AsciiBody(const std::string& path, const char* file_begin, const char* end, const PlyHeader& h, PlyData& data)
        : path_(path), begin_(file_begin), p_(file_begin + h.data_offset), end_(end), h_(h), data_(data) {}

    void run() {
        const PlyElement* v = h_.find("vertex");
        nv_ = v ? v->count : 0;
        for (const auto& e : h_.elements) {
            // Every value takes at least 2 bytes ("0 "), so a row takes 2 per property.
            if (!plausible_count(e.count, size_t(end_ - p_), 2 * std::max<size_t>(1, e.properties.size())))
                fail(p_, "header declares " + std::to_string(e.count) + " " + e.name + " elements, more than the " +
                             std::to_string(end_ - p_) + " remaining bytes can hold");
            if (&e == v) vertices(e);
            else if (e.name == "face") faces(e);
            else if (e.name == "tristrips") strips(e);
            else skip(e);
        }
    }

private:
    [[noreturn]] void fail(const char* at, const std::string& what) const { fail_at_line(path_, begin_, at, what); }

    double real(const PlyElement& e, uint64_t r) {
        p_ = skip_space(p_, end_);
        double v;
        const char* q = p_ < end_ ? parse_real(p_, end_, v) : nullptr;
        if (!q) bad(e, r);
        p_ = q;
        return v;
    }
    int64_t integer(const PlyElement& e, uint64_t r) {
        p_ = skip_space(p_, end_);
        int64_t v;
        const char* q = p_ < end_ ? parse_int_token(p_, end_, v) : nullptr;
        if (!q) {  // integers written as reals ("3.0") are accepted
            double d = real(e, r);
            // Range first: casting a double outside int64 (or NaN) is undefined.
            constexpr double two63 = 9223372036854775808.0;
            if (!(d >= -two63 && d < two63) || d != std::trunc(d)) fail(p_, "expected an integer in " + what(e, r));
            return int64_t(d);
        }
        p_ = q;
        return v;
    }
    [[noreturn]] void bad(const PlyElement& e, uint64_t r) const {
        if (p_ >= end_) fail(p_, "unexpected end of file in " + what(e, r));
        fail(p_, "invalid number " + quote_token(p_, end_) + " in " + what(e, r));
    }
    std::string what(const PlyElement& e, uint64_t r) const {
        return e.name + " " + std::to_string(r) + " of " + std::to_string(e.count);
    }
    int64_t list_count(const PlyElement& e, uint64_t r) {
        const char* at = skip_space(p_, end_);
        const int64_t n = integer(e, r);
        if (n < 0 || !plausible_count(uint64_t(n), size_t(end_ - p_), 2)) fail(at, "invalid list length in " + what(e, r));
        return n;
    }
    uint32_t index(int64_t i, const PlyElement& e, uint64_t r) const {
        if (i < 0 || uint64_t(i) >= nv_)
            fail(p_, "vertex index " + std::to_string(i) + " out of range (" + std::to_string(nv_) + " vertices) in " + what(e, r));
        return uint32_t(i);
    }

    void vertices(const PlyElement& e) {
        auto targets = prepare_vertex_targets(e, data_);
        for (uint64_t r = 0; r < e.count; ++r)
            for (size_t i = 0; i < e.properties.size(); ++i) {
                if (e.properties[i].is_list) {
                    for (int64_t n = list_count(e, r); n > 0; --n) real(e, r);
                    continue;
                }
                const double v = real(e, r);
                targets[i].store(size_t(r), v);
            }
    }

    void faces(const PlyElement& e) {
        int list = -1;
        const auto slots = face_color_slots(e, &list);
        if (list < 0) return skip(e);
        MeshArrays& m = data_.mesh;
        bool colors = false;
        for (auto& c : slots) colors |= c.component >= 0;
        const size_t reserve = plausible_reserve(e.count, size_t(end_ - p_), 8);
        m.face_offsets.reserve(reserve + 1);
        m.face_indices.reserve(3 * reserve);
        if (m.face_offsets.empty()) m.face_offsets.push_back(0);
        float c[4];
        for (uint64_t r = 0; r < e.count; ++r) {
            const size_t first = m.face_indices.size();
            c[0] = c[1] = c[2] = c[3] = 1.0f;
            for (size_t i = 0; i < e.properties.size(); ++i) {
                if (e.properties[i].is_list) {
                    const int64_t n = list_count(e, r);
                    for (int64_t k = 0; k < n; ++k) {
                        const int64_t v = integer(e, r);
                        if (int(i) == list) m.face_indices.push_back(index(v, e, r));
                    }
                    continue;
                }
                const double v = real(e, r);
                if (slots[i].component >= 0) c[slots[i].component] = float(v * slots[i].scale);
            }
            if (m.face_indices.size() - first < 3) {
                m.face_indices.resize(first);
                ++data_.short_faces;
                continue;
            }
            m.face_offsets.push_back(uint32_t(m.face_indices.size()));
            if (colors) m.face_colors.insert(m.face_colors.end(), c, c + 4);
        }
    }

    void strips(const PlyElement& e) {
        const int list = strip_list(e);
        if (list < 0) return skip(e);
        std::vector<int64_t> strip;
        for (uint64_t r = 0; r < e.count; ++r)
            for (size_t i = 0; i < e.properties.size(); ++i) {
                if (!e.properties[i].is_list) {
                    real(e, r);
                    continue;
                }
                const int64_t n = list_count(e, r);
                strip.clear();
                for (int64_t k = 0; k < n; ++k) {
                    const int64_t v = integer(e, r);
                    if (int(i) != list) continue;
                    if (v == -1) {
                        add_strip_triangles(strip, data_.mesh);
                        strip.clear();
                    } else {
                        strip.push_back(index(v, e, r));
                    }
                }
                if (int(i) == list) add_strip_triangles(strip, data_.mesh);
            }
    }

    void skip(const PlyElement& e) {
        for (uint64_t r = 0; r < e.count; ++r)
            for (const auto& p : e.properties) {
                if (p.is_list)
                    for (int64_t n = list_count(e, r); n > 0; --n) real(e, r);
                else
                    real(e, r);
            }
    }

    const std::string& path_;
    const char* begin_;
    const char* p_;
    const char* end_;
    const PlyHeader& h_;
    PlyData& data_;
    uint64_t nv_ = 0;
};

}  // namespace

void read_ply_ascii(const std::string& path, const char* file_begin, const char* end, const PlyHeader& h, PlyData& data) {
    AsciiBody(path, file_begin, end, h, data).run();
}

}  // namespace of::io
