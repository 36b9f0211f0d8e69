#include "openflipper/types/mesh_encoding.h"

#include <cstring>
#include <optional>
#include <span>

#include "openflipper/core/errors.h"
#include "openflipper/types/mesh_build.h"
#include "openflipper/types/mesh_object.h"

namespace of {

namespace {

template <class T>
bool any_set(const T* p, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (p[i] != T(0)) return true;
    return false;
}

// The property's storage as a pointer to its first scalar.
template <class Mesh, class H>
auto* storage(Mesh& mesh, H h) {
    auto& vec = mesh.property(h).data_vector();
    using Elem = std::remove_reference_t<decltype(vec[0])>;
    if constexpr (std::is_arithmetic_v<Elem>) return vec.empty() ? static_cast<Elem*>(nullptr) : vec.data();
    else return vec.empty() ? static_cast<typename Elem::value_type*>(nullptr) : vec[0].data();
}

// One named array of a mesh: where it lives, its dtype, shape and update.
struct Slot {
    void* data = nullptr;
    DType dtype = DType::Float64;
    std::vector<int64_t> shape;
    UpdateType update = UpdateType::Geometry;
    bool view = true;  // a writable numpy view of it exists
};

template <class Obj>
std::optional<Slot> slot_of(Obj& o, const std::string& name) {
    auto& m = o.mesh();
    const auto nv = int64_t(m.n_vertices()), nf = int64_t(m.n_faces()), ne = int64_t(m.n_edges()), nh = int64_t(m.n_halfedges());
    auto sel = [&](uint8_t* p, int64_t n) { return Slot{p, DType::Bool, {n}, UpdateType::Selection}; };
    if (name == "points") return Slot{m.n_vertices() ? const_cast<double*>(m.points()[0].data()) : nullptr, DType::Float64, {nv, 3}, UpdateType::Geometry};
    if (name == "vertex_normals") return Slot{storage(m, m.vertex_normals_pph()), DType::Float64, {nv, 3}, UpdateType::Normals};
    if (name == "face_normals") return Slot{storage(m, m.face_normals_pph()), DType::Float64, {nf, 3}, UpdateType::Normals};
    if (name == "vertex_colors" && m.has_vertex_colors())
        return Slot{storage(m, m.vertex_colors_pph()), DType::Float32, {nv, 4}, UpdateType::Color};
    if (name == "face_colors" && m.has_face_colors())
        return Slot{storage(m, m.face_colors_pph()), DType::Float32, {nf, 4}, UpdateType::Color};
    if (name == "texcoords" && m.has_vertex_texcoords2D())
        return Slot{storage(m, m.vertex_texcoords2D_pph()), DType::Float32, {nv, 2}, UpdateType::Geometry};
    if (name == "selection.vertices") return sel(o.vertex_selection_data(), nv);
    if (name == "selection.edges") return sel(o.edge_selection_data(), ne);
    if (name == "selection.halfedges") return sel(o.halfedge_selection_data(), nh);
    if (name == "selection.faces") return sel(o.face_selection_data(), nf);
    if (name == "feature.vertices") return Slot{storage(m, o.vertex_feature()), DType::UInt8, {nv}, UpdateType::Geometry, false};
    if (name == "feature.edges") return Slot{storage(m, o.edge_feature()), DType::UInt8, {ne}, UpdateType::Geometry, false};
    if (name == "source_index") return Slot{storage(m, o.vertex_source_index()), DType::Int32, {nv}, UpdateType::Geometry, false};
    return std::nullopt;
}

const char* const kSlotNames[] = {"points",           "vertex_normals",    "face_normals",        "vertex_colors",
                                  "face_colors",      "texcoords",         "selection.vertices",  "selection.edges",
                                  "selection.halfedges", "selection.faces", "feature.vertices",   "feature.edges",
                                  "source_index"};

size_t slot_bytes(const Slot& s) {
    size_t n = dtype_size(s.dtype);
    for (int64_t d : s.shape) n *= size_t(d);
    return n;
}

// Creates the arrays a mesh may lack, for an assignment.
template <class Obj>
void request(Obj& o, const std::string& name) {
    auto& m = o.mesh();
    if (name == "vertex_colors") m.request_vertex_colors();
    else if (name == "face_colors") m.request_face_colors();
    else if (name == "texcoords") m.request_vertex_texcoords2D();
}

template <class Obj>
void assign(Obj& o, const std::string& name, const NdArray& a) {
    auto& m = o.mesh();
    if (name == "corner_texcoords") {  // kept per halfedge: copied corner by corner, in face order
        const int64_t corners = int64_t(n_face_corners(m));
        if (a.dtype != DType::Float32 || a.shape != std::vector<int64_t>{corners, 2})
            throw InvalidInput("corner_texcoords must be float32 (" + std::to_string(corners) + ", 2), got " + a.describe());
        m.request_halfedge_texcoords2D();
        const float* p = a.values<float>().data();
        for (auto fh : m.faces())
            for (auto h : m.fh_range(fh)) m.set_texcoord2D(h, {p[0], p[1]}), p += 2;
        return;
    }
    auto probe = slot_of(o, name);
    if (!probe && name != "vertex_colors" && name != "face_colors" && name != "texcoords") {
        std::string known;
        for (const char* n : kSlotNames) known += (known.empty() ? "" : ", ") + std::string(n);
        throw InvalidInput(std::string(o.type_name()) + " has no array '" + name + "' (arrays: " + known + ", corner_texcoords)");
    }
    if (!probe) {  // an array the mesh does not have yet: check against the shape it will have
        const int64_t rows = name == "face_colors" ? int64_t(m.n_faces()) : int64_t(m.n_vertices());
        probe = Slot{nullptr, DType::Float32, {rows, name == "texcoords" ? 2 : 4}};
    }
    if (a.dtype != probe->dtype || a.shape != probe->shape) {
        std::string want = std::string(dtype_name(probe->dtype)) + " (";
        for (size_t i = 0; i < probe->shape.size(); ++i) want += (i ? ", " : "") + std::to_string(probe->shape[i]);
        throw InvalidInput(name + " must be " + want + (probe->shape.size() == 1 ? ",)" : ")") + ", got " + a.describe());
    }
    if (a.dtype == DType::Bool)
        for (std::byte b : std::span(a.data(), a.nbytes()))
            if (unsigned(b) > 1) throw InvalidInput(name + ": a bool mask holds a byte other than 0 and 1");
    request(o, name);
    auto s = slot_of(o, name);
    if (a.nbytes()) std::memcpy(s->data, a.data(), a.nbytes());
}

template <class Obj>
EncodedObject encode(const DataObject& obj) {
    auto& o = const_cast<Obj&>(dynamic_cast<const Obj&>(obj));  // the masks' accessors are not const; nothing is written
    MeshArrays a = to_arrays(o);
    EncodedObject e;
    e.type = o.type_name();
    e.arrays["points"] = NdArray::copy_of(a.points.data(), {int64_t(a.n_vertices()), 3});
    std::vector<int32_t> offsets(a.face_offsets.begin(), a.face_offsets.end()), indices(a.face_indices.begin(), a.face_indices.end());
    if (offsets.empty()) offsets.push_back(0);
    e.arrays["face_offsets"] = NdArray::copy_of(offsets.data(), {int64_t(offsets.size())});
    e.arrays["face_indices"] = NdArray::copy_of(indices.data(), {int64_t(indices.size())});
    if (!a.corner_texcoords.empty())
        e.arrays["corner_texcoords"] = NdArray::copy_of(a.corner_texcoords.data(), {int64_t(a.corner_texcoords.size() / 2), 2});
    for (const char* name : kSlotNames) {
        if (std::string(name) == "points") continue;
        auto s = slot_of(o, name);
        if (!s) continue;
        const bool optional_mask = s->dtype != DType::Float64 && s->dtype != DType::Float32;
        if (optional_mask && !any_set(static_cast<const uint8_t*>(s->data), slot_bytes(*s))) continue;  // all zero: a new mesh's
        std::vector<std::byte> bytes(slot_bytes(*s));
        if (!bytes.empty()) std::memcpy(bytes.data(), s->data, bytes.size());
        e.arrays[name] = NdArray::from_bytes(s->dtype, s->shape, std::move(bytes));
    }
    return e;
}

const NdArray* find(const EncodedObject& e, const std::string& name) {
    auto it = e.arrays.find(name);
    return it == e.arrays.end() ? nullptr : &it->second;
}

const NdArray& need(const EncodedObject& e, const std::string& name, DType t, size_t dims) {
    const NdArray* a = find(e, name);
    if (!a) throw InvalidInput(e.type + ": the encoded mesh has no '" + name + "'");
    if (a->dtype != t || a->shape.size() != dims)
        throw InvalidInput(e.type + ": '" + name + "' must be " + dtype_name(t) + " with " + std::to_string(dims) + " dimension(s), got " +
                           a->describe());
    return *a;
}

template <class Obj>
std::unique_ptr<DataObject> decode(const EncodedObject& e) {
    const NdArray& points = need(e, "points", DType::Float64, 2);
    const NdArray& offsets = need(e, "face_offsets", DType::Int32, 1);
    const NdArray& indices = need(e, "face_indices", DType::Int32, 1);
    if (points.shape[1] != 3) throw InvalidInput(e.type + ": points must be (n, 3), got " + points.describe());
    MeshArrays a;
    a.points.assign(points.values<double>().begin(), points.values<double>().end());
    auto off = offsets.values<int32_t>();
    auto idx = indices.values<int32_t>();
    if (off.empty() || off.front() != 0 || size_t(off.back()) != idx.size())
        throw InvalidInput(e.type + ": face_offsets must start at 0 and end at len(face_indices)");
    for (size_t f = 0; f + 1 < off.size(); ++f)
        if (off[f + 1] < off[f] + 3) throw InvalidInput(e.type + ": face " + std::to_string(f) + " has fewer than 3 corners");
    for (int32_t v : idx)
        if (v < 0 || size_t(v) >= a.n_vertices())
            throw InvalidInput(e.type + ": face index " + std::to_string(v) + " out of range [0, " + std::to_string(a.n_vertices()) + ")");
    if (off.size() > 1) {
        a.face_offsets.assign(off.begin(), off.end());
        a.face_indices.assign(idx.begin(), idx.end());
    }
    if constexpr (std::is_same_v<Obj, TriangleMeshObject>)
        if (!a.all_triangles()) throw InvalidInput("TriangleMesh: the encoded faces are not all triangles");
    if (const NdArray* c = find(e, "corner_texcoords")) {
        if (c->dtype != DType::Float32 || c->shape != std::vector<int64_t>{int64_t(idx.size()), 2})
            throw InvalidInput(e.type + ": corner_texcoords must be float32 (" + std::to_string(idx.size()) + ", 2), got " + c->describe());
        a.corner_texcoords.assign(c->values<float>().begin(), c->values<float>().end());
    }
    LoadRepairs repairs;
    std::unique_ptr<Obj> obj;
    if constexpr (std::is_same_v<Obj, TriangleMeshObject>) obj = build_triangle_mesh(a, &repairs);
    else obj = build_poly_mesh(a, &repairs);
    if (repairs.any() || obj->mesh().n_faces() + 1 != std::max<size_t>(off.size(), 1))
        throw InvalidInput(e.type + ": the encoded faces do not make a clean manifold mesh (a log holds meshes as built)");
    for (auto& [name, arr] : e.arrays) {
        if (name == "points" || name == "face_offsets" || name == "face_indices" || name == "corner_texcoords") continue;
        assign(*obj, name, arr);
    }
    return obj;
}

template <class Obj>
std::vector<ArraySlot> view_slots(DataObject& obj) {
    auto& o = dynamic_cast<Obj&>(obj);
    std::vector<ArraySlot> out;
    for (const char* name : kSlotNames) {
        auto s = slot_of(o, name);
        if (s && s->view) out.push_back(ArraySlot{name, s->data, s->dtype, s->shape, s->update});
    }
    return out;
}

}  // namespace

template <class Obj>
void set_mesh_recording_hooks(TypeHooks& hooks) {
    hooks.encode = encode<Obj>;
    hooks.decode = decode<Obj>;
    hooks.arrays = view_slots<Obj>;
    hooks.assign_array = [](DataObject& obj, const std::string& name, const NdArray& a) { assign(dynamic_cast<Obj&>(obj), name, a); };
    hooks.derive = [](DataObject& obj, UpdateType what) {
        if (touches(what, UpdateType::Geometry) && !touches(what, UpdateType::Normals)) dynamic_cast<Obj&>(obj).mesh().update_normals();
    };
}

template void set_mesh_recording_hooks<TriangleMeshObject>(TypeHooks&);
template void set_mesh_recording_hooks<PolyMeshObject>(TypeHooks&);

}  // namespace of
