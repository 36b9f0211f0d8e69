#include "openflipper/render/array_gpu.h"

#include <cmath>
#include <cstring>
#include <numeric>

#include "openflipper/core/errors.h"

namespace of {

namespace {

bool present(const NdArray& a) { return a.bytes != nullptr; }

[[noreturn]] void refuse(const DataObject& obj, const std::string& name, const std::string& want, const NdArray& a) {
    throw InvalidInput(obj.type_name() + " geometry: '" + name + "' must be " + want + ", got " + a.describe());
}

// Element i of a numeric array as T.
template <class T>
T element(const NdArray& a, size_t i) {
    const std::byte* p = a.data() + i * dtype_size(a.dtype);
    auto read = [p]<class S>(S) {
        S v;
        std::memcpy(&v, p, sizeof(S));
        return T(v);
    };
    switch (a.dtype) {
        case DType::Bool: return read(uint8_t{});
        case DType::UInt8: return read(uint8_t{});
        case DType::Int32: return read(int32_t{});
        case DType::UInt32: return read(uint32_t{});
        case DType::Int64: return read(int64_t{});
        case DType::Float32: return read(float{});
        case DType::Float64: return read(double{});
    }
    return T{};
}

bool is_float(DType t) { return t == DType::Float32 || t == DType::Float64; }
bool is_index(DType t) { return t == DType::Int32 || t == DType::Int64 || t == DType::UInt32; }

std::vector<float> floats(const DataObject& obj, const std::string& name, const NdArray& a, size_t rows, size_t width) {
    if (!is_float(a.dtype) || a.shape != std::vector<int64_t>{int64_t(rows), int64_t(width)})
        refuse(obj, name, "float (" + std::to_string(rows) + ", " + std::to_string(width) + ")", a);
    std::vector<float> out(a.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = element<float>(a, i);
    return out;
}

std::vector<uint32_t> indices(const DataObject& obj, const std::string& name, const NdArray& a, size_t width, size_t n_points) {
    if (!present(a)) return {};
    if (!is_index(a.dtype) || a.shape.size() != 2 || a.shape[1] != int64_t(width))
        refuse(obj, name, "integer point indices of shape (m, " + std::to_string(width) + ")", a);
    std::vector<uint32_t> out(a.size());
    for (size_t i = 0; i < out.size(); ++i) {
        int64_t v = element<int64_t>(a, i);
        if (v < 0 || uint64_t(v) >= n_points)
            throw IndexOutOfRange(obj.type_name() + " geometry: '" + name + "' refers to point " + std::to_string(v) + " of " +
                                  std::to_string(n_points));
        out[i] = uint32_t(v);
    }
    return out;
}

std::vector<uint32_t> colors(const DataObject& obj, const NdArray& a, size_t n) {
    bool shape_ok = a.shape.size() == 2 && a.shape[0] == int64_t(n) && (a.shape[1] == 3 || a.shape[1] == 4);
    if (!shape_ok || !(is_float(a.dtype) || a.dtype == DType::UInt8))
        refuse(obj, "colors", "(" + std::to_string(n) + ", 3) or (" + std::to_string(n) + ", 4) floats in 0..1 or uint8", a);
    const size_t w = size_t(a.shape[1]);
    const float scale = a.dtype == DType::UInt8 ? 1.0f / 255.0f : 1.0f;
    std::vector<uint32_t> out(n);
    for (size_t i = 0; i < n; ++i) {
        float c[4] = {0, 0, 0, 1};
        for (size_t k = 0; k < w; ++k) c[k] = element<float>(a, i * w + k) * scale;
        out[i] = pack_rgba8(c[0], c[1], c[2], c[3]);
    }
    return out;
}

// Area-weighted vertex normals of the triangles.
std::vector<float> vertex_normals(const std::vector<float>& pos, const std::vector<uint32_t>& tris) {
    std::vector<double> acc(pos.size(), 0.0);
    for (size_t t = 0; t + 2 < tris.size(); t += 3) {
        const float* p0 = &pos[3 * size_t(tris[t])];
        const float* p1 = &pos[3 * size_t(tris[t + 1])];
        const float* p2 = &pos[3 * size_t(tris[t + 2])];
        double e1[3], e2[3];
        for (int k = 0; k < 3; ++k) e1[k] = double(p1[k]) - p0[k], e2[k] = double(p2[k]) - p0[k];
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) acc[3 * size_t(tris[t + size_t(c)]) + size_t(k)] += n[k];
    }
    std::vector<float> out(pos.size(), 0.0f);
    for (size_t v = 0; v + 2 < acc.size(); v += 3) {
        double l = std::sqrt(acc[v] * acc[v] + acc[v + 1] * acc[v + 1] + acc[v + 2] * acc[v + 2]);
        if (l > 0)
            for (int k = 0; k < 3; ++k) out[v + size_t(k)] = float(acc[v + size_t(k)] / l);
    }
    return out;
}

class ArrayGpu final : public GpuGeometryBuilder {
public:
    explicit ArrayGpu(DrawArraysFn fn) : fn_(std::move(fn)) {}

    void update(const DataObject& obj, GpuBuild& b) const override {
        DrawArrays d = fn_(obj);
        // Validate everything before the first upload, so a refused geometry leaves the old buffers.
        if (!present(d.points) || d.points.shape.size() != 2) refuse(obj, "points", "float (n, 3)", d.points);
        const size_t n = size_t(d.points.shape[0]);
        std::vector<float> pos = floats(obj, "points", d.points, n, 3);
        std::vector<uint32_t> lines = indices(obj, "lines", d.lines, 2, n);
        std::vector<uint32_t> tris = indices(obj, "triangles", d.triangles, 3, n);
        std::vector<uint32_t> vc = present(d.colors) ? colors(obj, d.colors, n) : std::vector<uint32_t>{};
        std::vector<float> nrm = present(d.normals) ? floats(obj, "normals", d.normals, n, 3) : vertex_normals(pos, tris);

        GpuGeometry& g = b.geometry;
        b.upload(g.positions, pos);
        b.upload(g.normals, nrm);
        b.upload(g.edges, lines);
        b.upload(g.triangles, tris);
        b.upload(g.colors, vc);
        g.n_vertices = uint32_t(n);
        g.n_edge_indices = uint32_t(lines.size());
        g.n_triangle_indices = uint32_t(tris.size());
        g.has_vertex_colors = !vc.empty();
        b.triangle_primitive.resize(tris.size() / 3);
        std::iota(b.triangle_primitive.begin(), b.triangle_primitive.end(), 0u);
    }

private:
    DrawArraysFn fn_;
};

}  // namespace

std::shared_ptr<const GpuGeometryBuilder> array_gpu(DrawArraysFn fn) {
    if (!fn) throw InvalidInput("array GPU geometry needs a function that returns the arrays to draw");
    return std::make_shared<ArrayGpu>(std::move(fn));
}

}  // namespace of
