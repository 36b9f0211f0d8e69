#include "openflipper/plugins/file_ply/ply_rows.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/plugins/file_common/fresh_pages.h"
#include "openflipper/types/parallel_chunks.h"

namespace of::io {

namespace {

// Rows per parallel chunk: below that a second thread costs more than it saves.
constexpr size_t kMinChunk = size_t(1) << 16;
constexpr size_t kPerThread = 2;  // chunks per thread: some balance when the other core is busy

template <class T, bool Big>
void column(const char* base, size_t rs, size_t b, size_t e, const PlyTarget& t) {
    for (size_t r = b; r < e; ++r) t.store(r, double(load_value<T>(base + r * rs, Big)));
}

template <bool Big>
void column(const char* base, size_t rs, size_t b, size_t e, PlyType type, const PlyTarget& t) {
    with_ply_type(type, [&](auto v) { column<decltype(v), Big>(base, rs, b, e, t); });
}

// x, y and z in one pass instead of three strided ones.
template <class T, bool Big>
void xyz_rows(const char* rows, size_t rs, size_t b, size_t e, const size_t off[3], double* out) {
    for (size_t r = b; r < e; ++r) {
        const char* p = rows + r * rs;
        out[3 * r] = double(load_value<T>(p + off[0], Big));
        out[3 * r + 1] = double(load_value<T>(p + off[1], Big));
        out[3 * r + 2] = double(load_value<T>(p + off[2], Big));
    }
}

// 0, 1, 2 for a property named x, y, z; -1 otherwise.
int axis(const std::string& name) { return name.size() == 1 && name[0] >= 'x' && name[0] <= 'z' ? name[0] - 'x' : -1; }

// Where x, y, z are read from when one pass can read them: the last
// property of each name (the general order lets a later column overwrite an
// earlier one; the fused pass replaces all of them), one float type.
struct Xyz {
    size_t off[3] = {0, 0, 0};
    PlyType type = PlyType::Float32;
    double* out = nullptr;  // null: x, y, z are read as columns
};

Xyz fused_xyz(const PlyElement& e, const std::vector<PlyTarget>& t, const std::vector<size_t>& off) {
    Xyz x;
    int prop[3] = {-1, -1, -1};
    for (size_t i = 0; i < e.properties.size(); ++i)
        if (const int a = axis(e.properties[i].name); a >= 0) {
            prop[a] = int(i);
            x.off[a] = off[i];
        }
    if (prop[0] < 0 || prop[1] < 0 || prop[2] < 0) return x;
    const PlyTarget &tx = t[size_t(prop[0])], &ty = t[size_t(prop[1])], &tz = t[size_t(prop[2])];
    x.type = e.properties[size_t(prop[0])].type;
    const bool same = e.properties[size_t(prop[1])].type == x.type && e.properties[size_t(prop[2])].type == x.type;
    const bool floats = x.type == PlyType::Float32 || x.type == PlyType::Float64;
    const bool layout = tx.d && ty.d == tx.d + 1 && tz.d == tx.d + 2 && tx.stride == 3 && ty.stride == 3 &&
                        tz.stride == 3 && tx.scale == 1.0 && ty.scale == 1.0 && tz.scale == 1.0;
    if (same && floats && layout) x.out = tx.d;
    return x;
}

template <bool Big>
void vertex_chunk(const char* rows, const PlyElement& e, size_t rs, const std::vector<size_t>& off, const Xyz& xyz,
                  const std::vector<PlyTarget>& t, size_t b, size_t end) {
    if (xyz.out) {
        if (xyz.type == PlyType::Float32)
            xyz_rows<float, Big>(rows, rs, b, end, xyz.off, xyz.out);
        else
            xyz_rows<double, Big>(rows, rs, b, end, xyz.off, xyz.out);
    }
    for (size_t i = 0; i < e.properties.size(); ++i)
        if (t[i].used() && !(xyz.out && axis(e.properties[i].name) >= 0))
            column<Big>(rows + off[i], rs, b, end, e.properties[i].type, t[i]);
}

// One chunk of triangle rows; false at the first block with a count other
// than 3 or an index >= nv. Indices are read as uint32: a negative int32 is
// then >= 2^31, above every nv the caller allows. *repeats: some triangle
// uses a vertex twice (the mesh build drops it).
template <bool Big>
bool triangle_chunk(const char* rows, size_t b, size_t e, uint32_t nv, uint32_t* idx, uint32_t* offsets, char* repeats) {
    unsigned same = 0;
    constexpr size_t kBlock = 4096;  // rows between checks, so a bad file stops early
    for (size_t s = b; s < e; s += kBlock) {
        const size_t stop = std::min(e, s + kBlock);
        unsigned bad = 0;
        uint32_t top = 0;
        size_t r = s;
#if defined(__GNUC__)
        if constexpr (Big == (__BYTE_ORDER__ == __ORDER_BIG_ENDIAN__)) {
            // A row as 16 bytes: its 3 indices and 4 bytes of the next row, whose store overwrites that
            // lane; so never the chunk's last row (the next chunk's first index, or the file's end).
            // One load and one range check per row instead of three (bench/bench_io.py).
            using U4 = uint32_t __attribute__((vector_size(16)));
            const U4 limit = {nv, nv, nv, nv};
            U4 over = {0, 0, 0, 0}, eq = {0, 0, 0, 0};
            for (const size_t last = std::min(stop, e - 1); r < last; ++r) {
                const char* p = rows + 13 * r;
                bad |= uint8_t(p[0]) ^ 3u;
                U4 v;
                std::memcpy(&v, p + 1, 16);
                std::memcpy(idx + 3 * r, &v, 16);
                over |= U4(v >= limit);
                eq |= U4(v == __builtin_shufflevector(v, v, 1, 2, 0, 3));  // i0 == i1, i1 == i2, i2 == i0
                offsets[r + 1] = uint32_t(3 * (r + 1));
            }
            if (over[0] | over[1] | over[2]) return false;
            same |= eq[0] | eq[1] | eq[2];
        }
#endif
        for (; r < stop; ++r) {
            const char* p = rows + 13 * r;
            bad |= uint8_t(p[0]) ^ 3u;
            const uint32_t i0 = load_value<uint32_t>(p + 1, Big), i1 = load_value<uint32_t>(p + 5, Big),
                           i2 = load_value<uint32_t>(p + 9, Big);
            idx[3 * r] = i0;
            idx[3 * r + 1] = i1;
            idx[3 * r + 2] = i2;
            top = std::max(top, std::max(i0, std::max(i1, i2)));
            same |= unsigned(i0 == i1) | unsigned(i1 == i2) | unsigned(i0 == i2);
            offsets[r + 1] = uint32_t(3 * (r + 1));
        }
        if (bad || top >= nv) return false;
    }
    *repeats = char(same != 0);
    return true;
}

}  // namespace

void read_vertex_rows(const char* rows, const PlyElement& e, bool big, const std::vector<PlyTarget>& t) {
    const size_t n = size_t(e.count), rs = e.row_size();
    std::vector<size_t> off(e.properties.size());
    for (size_t i = 1; i < off.size(); ++i) off[i] = off[i - 1] + ply_type_size(e.properties[i - 1].type);
    const Xyz xyz = fused_xyz(e, t, off);
    detail::parallel_chunks(n, kMinChunk, kPerThread, [&](size_t, size_t b, size_t end) {
        if (big)
            vertex_chunk<true>(rows, e, rs, off, xyz, t, b, end);
        else
            vertex_chunk<false>(rows, e, rs, off, xyz, t, b, end);
    });
}

bool triangle_layout(const PlyElement& e) {
    if (e.properties.size() != 1) return false;
    const PlyProperty& p = e.properties[0];
    return p.is_list && p.count_type == PlyType::UInt8 && (p.type == PlyType::Int32 || p.type == PlyType::UInt32) &&
           (p.name == "vertex_indices" || p.name == "vertex_index");
}

bool read_triangle_rows(const char* rows, size_t n, bool big, uint64_t nv, MeshArrays& m, FaceFacts* facts) {
    if (n == 0 || uint8_t(rows[0]) != 3 || nv > uint64_t(INT32_MAX) || n > (UINT32_MAX - 3) / 3) return false;
    resize_fresh(m.face_indices, 3 * n);
    resize_fresh(m.face_offsets, n + 1);  // unset (IndexBuffer): the chunks write every end
    m.face_offsets[0] = 0;
    const size_t chunks = detail::chunk_count(n, kMinChunk, kPerThread);
    std::vector<char> ok(chunks, 0);
    std::vector<char> repeats(chunks, 0);
    detail::parallel_chunks(n, kMinChunk, kPerThread, [&](size_t c, size_t b, size_t e) {
        uint32_t* idx = m.face_indices.data();
        uint32_t* off = m.face_offsets.data();
        ok[c] = big ? triangle_chunk<true>(rows, b, e, uint32_t(nv), idx, off, &repeats[c])
                    : triangle_chunk<false>(rows, b, e, uint32_t(nv), idx, off, &repeats[c]);
    });
    if (std::all_of(ok.begin(), ok.end(), [](char c) { return c != 0; })) {
        *facts = {true, std::none_of(repeats.begin(), repeats.end(), [](char r) { return r != 0; }), true};
        return true;
    }
    m.face_indices.clear();
    m.face_offsets.clear();
    return false;
}

}  // namespace of::io
