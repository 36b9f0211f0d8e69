// Binary PLY bodies (little and big endian).
#include <cstdint>
#include <type_traits>

#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/plugins/file_common/plausible_count.h"
#include "openflipper/plugins/file_ply/ply_elements.h"
#include "openflipper/plugins/file_ply/ply_rows.h"

namespace of::io {

namespace {

double load_real(const char* p, PlyType t, bool big) {
    return with_ply_type(t, [&](auto v) { return double(load_value<decltype(v)>(p, big)); });
}

// A float list item (a vertex index) as an integer, saturated (converting a
// value beyond int64 is undefined); NaN gives INT64_MIN. Both ends are out
// of every index range.
int64_t float_to_int(double v) {
    if (v >= 9.2e18) return INT64_MAX;
    return v > -9.2e18 ? int64_t(v) : INT64_MIN;
}

int64_t load_int(const char* p, PlyType t, bool big) {
    return with_ply_type(t, [&](auto v) -> int64_t {
        using T = decltype(v);
        if constexpr (std::is_floating_point_v<T>)
            return float_to_int(double(load_value<T>(p, big)));
        else
            return int64_t(load_value<T>(p, big));
    });
}

class BinaryBody {
public:
    BinaryBody(const std::string& path, const char* file_begin, const char* end, const PlyHeader& h, PlyData& data)
        : in_(file_begin, file_begin + h.data_offset, end, path, h.format == PlyFormat::BinaryBigEndian),
          h_(h),
          data_(data) {}

    void run() {
        const PlyElement* v = h_.find("vertex");
        nv_ = v ? v->count : 0;
        for (const auto& e : h_.elements) {
            if (&e == v) vertices(e);
            else if (e.name == "face") faces(e);
            else if (e.name == "tristrips") strips(e);
            else skip(e);
        }
    }

private:
    std::string row_what(const PlyElement& e, uint64_t r) const {
        return e.name + " " + std::to_string(r) + " of " + std::to_string(e.count);
    }

    void check_fixed(const PlyElement& e) {
        const size_t rs = e.row_size();
        if (!plausible_count(e.count, in_.remaining(), rs))
            in_.fail("header declares " + std::to_string(e.count) + " " + e.name + " elements (" + std::to_string(rs) +
                     " bytes each) but only " + std::to_string(in_.remaining()) + " bytes are left");
    }

    void vertices(const PlyElement& e) {
        if (e.fixed_size()) {
            check_fixed(e);
            read_vertex_rows(in_.pos(), e, in_.big_endian(), prepare_vertex_targets(e, data_));
            in_.skip(e.row_size() * size_t(e.count));
            return;
        }
        // Vertices with list properties: row by row (each row is at least its list counts long).
        if (!plausible_count(e.count, in_.remaining(), 1)) in_.fail("vertex count " + std::to_string(e.count) + " exceeds the file size");
        auto targets = prepare_vertex_targets(e, data_);
        for (uint64_t r = 0; r < e.count; ++r)
            for (size_t i = 0; i < e.properties.size(); ++i) {
                const auto& p = e.properties[i];
                if (p.is_list) {
                    skip_list(p, e, r);
                    continue;
                }
                const size_t s = ply_type_size(p.type);
                in_.need(s, "vertex property");
                if (targets[i].used()) targets[i].store(size_t(r), load_real(in_.pos(), p.type, in_.big_endian()));
                in_.skip(s);
            }
    }

    int64_t list_count(const PlyProperty& p, const PlyElement& e, uint64_t r) {
        const size_t cs = ply_type_size(p.count_type);
        in_.need(cs, "list count");
        const int64_t n = load_int(in_.pos(), p.count_type, in_.big_endian());
        if (n < 0) in_.fail("negative list length in " + row_what(e, r));
        in_.skip(cs);
        in_.need(size_t(n) * ply_type_size(p.type), "list items");
        return n;
    }

    void skip_list(const PlyProperty& p, const PlyElement& e, uint64_t r) {
        const int64_t n = list_count(p, e, r);
        in_.skip(size_t(n) * ply_type_size(p.type));
    }

    uint32_t index(int64_t i, const PlyElement& e, uint64_t r) {
        if (i < 0 || uint64_t(i) >= nv_)
            in_.fail("vertex index " + std::to_string(i) + " out of range (" + std::to_string(nv_) + " vertices) in " +
                     row_what(e, r));
        return uint32_t(i);
    }

    void faces(const PlyElement& e) {
        int list = -1;
        MeshArrays& m = data_.mesh;
        const auto slots = face_color_slots(e, &list);
        if (list < 0) return skip(e);
        // The common layout: all triangles in 13-byte rows (a miss falls through and reads it again here).
        FaceFacts facts;
        if (triangle_layout(e) && m.face_offsets.empty() && plausible_count(e.count, in_.remaining(), 13) &&
            read_triangle_rows(in_.pos(), size_t(e.count), in_.big_endian(), nv_, m, &facts)) {
            in_.skip(13 * size_t(e.count));
            data_.face_facts = facts;
            return;
        }
        data_.face_facts.reset();  // faces from here on are checked at load
        // Each face takes at least its list count bytes.
        const size_t min_row = ply_type_size(e.properties[size_t(list)].count_type);
        const size_t reserve = plausible_reserve(e.count, in_.remaining(), min_row + 3 * ply_type_size(e.properties[size_t(list)].type));
        m.face_offsets.reserve(reserve + 1);
        m.face_indices.reserve(3 * reserve);
        if (m.face_offsets.empty()) m.face_offsets.push_back(0);
        bool colors = false;
        for (auto& c : slots) colors |= c.component >= 0;
        const auto& lp = e.properties[size_t(list)];
        const bool big = in_.big_endian();
        if (e.properties.size() == 1 && lp.count_type == PlyType::UInt8 &&
            (lp.type == PlyType::Int32 || lp.type == PlyType::UInt32)) {
            for (uint64_t r = 0; r < e.count; ++r) {  // the common case: uchar count, int indices
                in_.need(1, "face");
                const size_t n = uint8_t(*in_.pos());
                in_.skip(1);
                in_.need(4 * n, "face indices");
                const char* q = in_.pos();
                const size_t first = m.face_indices.size();
                for (size_t k = 0; k < n; ++k) {
                    const int64_t i = lp.type == PlyType::Int32 ? int64_t(load_value<int32_t>(q + 4 * k, big))
                                                                : int64_t(load_value<uint32_t>(q + 4 * k, big));
                    m.face_indices.push_back(index(i, e, r));
                }
                in_.skip(4 * n);
                commit_face(first);
            }
            return;
        }
        std::vector<float> scratch(4);
        for (uint64_t r = 0; r < e.count; ++r) {
            const size_t first = m.face_indices.size();
            scratch.assign(4, 1.0f);
            for (size_t i = 0; i < e.properties.size(); ++i) {
                const auto& p = e.properties[i];
                if (p.is_list) {
                    if (int(i) != list) {
                        skip_list(p, e, r);
                        continue;
                    }
                    const int64_t n = list_count(p, e, r);
                    const size_t s = ply_type_size(p.type);
                    for (int64_t k = 0; k < n; ++k) m.face_indices.push_back(index(load_int(in_.pos() + size_t(k) * s, p.type, big), e, r));
                    in_.skip(size_t(n) * s);
                    continue;
                }
                const size_t s = ply_type_size(p.type);
                in_.need(s, "face property");
                const auto& c = slots[i];
                if (c.component >= 0) scratch[size_t(c.component)] = float(load_real(in_.pos(), p.type, big) * c.scale);
                in_.skip(s);
            }
            if (commit_face(first) && colors) m.face_colors.insert(m.face_colors.end(), scratch.begin(), scratch.end());
        }
    }

    // Closes the face started at `first`; drops it when it has under 3 corners.
    bool commit_face(size_t first) {
        MeshArrays& m = data_.mesh;
        if (m.face_indices.size() - first < 3) {
            m.face_indices.resize(first);
            ++data_.short_faces;
            return false;
        }
        m.face_offsets.push_back(uint32_t(m.face_indices.size()));
        return true;
    }

    void strips(const PlyElement& e) {
        const int list = strip_list(e);
        if (list < 0) return skip(e);
        data_.face_facts.reset();
        const bool big = in_.big_endian();
        std::vector<int64_t> strip;
        for (uint64_t r = 0; r < e.count; ++r)
            for (size_t i = 0; i < e.properties.size(); ++i) {
                const auto& p = e.properties[i];
                if (!p.is_list) {
                    in_.skip(ply_type_size(p.type), "tristrips property");
                    continue;
                }
                if (int(i) != list) {
                    skip_list(p, e, r);
                    continue;
                }
                const int64_t n = list_count(p, e, r);
                const size_t s = ply_type_size(p.type);
                data_.mesh.face_indices.reserve(data_.mesh.face_indices.size() + 3 * size_t(n));
                strip.clear();
                for (int64_t k = 0; k < n; ++k) {
                    const int64_t v = load_int(in_.pos() + size_t(k) * s, p.type, big);
                    if (v == -1) {
                        add_strip_triangles(strip, data_.mesh);
                        strip.clear();
                    } else {
                        strip.push_back(index(v, e, r));
                    }
                }
                add_strip_triangles(strip, data_.mesh);
                in_.skip(size_t(n) * s);
            }
    }

    void skip(const PlyElement& e) {
        if (e.fixed_size()) {
            check_fixed(e);
            in_.skip(e.row_size() * size_t(e.count));
            return;
        }
        for (uint64_t r = 0; r < e.count; ++r)
            for (const auto& p : e.properties) {
                if (p.is_list)
                    skip_list(p, e, r);
                else
                    in_.skip(ply_type_size(p.type), "element data");
            }
    }

    BinaryReader in_;
    const PlyHeader& h_;
    PlyData& data_;
    uint64_t nv_ = 0;
};

}  // namespace

void read_ply_binary(const std::string& path, const char* file_begin, const char* end, const PlyHeader& h, PlyData& data) {
    BinaryBody(path, file_begin, end, h, data).run();
}

}  // namespace of::io
