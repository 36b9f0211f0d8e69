// Bindings of cpp/types meshes: TriangleMesh and PolyMesh with numpy views
// of their own storage (no copies) and cached index arrays.
#include "openflipper/bindings/bindings.h"
#include "openflipper/bindings/color_values.h"
#include "openflipper/bindings/mask_values.h"
#include "openflipper/core/finite_positions.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/mesh_build.h"
#include "openflipper/types/mesh_info.h"
#include "openflipper/types/mesh_object_info.h"
#include "openflipper/types/mesh_object.h"
#include "openflipper/types/mesh_vertex_map.h"
#include "openflipper/types/thread_limit.h"

namespace of::py_bind {

namespace {

using IndexArray = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;
using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

void check_points(const py::array& a, const char* what) {
    if (a.ndim() != 2 || a.shape(1) != 3)
        throw py::value_error(std::string(what) + " must have shape (n, 3), got " + std::string(py::str(a.attr("shape"))));
}

void check_numeric(const py::array& a, const char* what, bool integer) {
    char kind = a.dtype().kind();
    bool ok = integer ? (kind == 'i' || kind == 'u') : (kind == 'f' || kind == 'i' || kind == 'u');
    if (!ok)
        throw py::type_error(std::string(what) + " must be " + (integer ? "an integer" : "a float") + " array, got dtype " +
                             std::string(py::str(a.dtype())));
}

// Builds MeshArrays from V (n,3) and either F (f,k) or CSR offsets + indices.
MeshArrays arrays_from_python(py::array V, py::object F, py::object offsets) {
    check_numeric(V, "vertices", false);
    check_points(V, "vertices");
    PointArray v = V;
    if (const std::string problem = positions_problem(v.data(), size_t(v.shape(0))); !problem.empty())
        throw py::value_error("vertices: " + problem + "; positions must be finite");
    MeshArrays a;
    a.points.assign(v.data(), v.data() + v.size());
    auto append_index = [&](int64_t i) {
        if (i < 0 || i >= int64_t(a.n_vertices()))
            throw IndexOutOfRange("face index " + std::to_string(i) + " out of range [0, " + std::to_string(a.n_vertices()) + ")");
        a.face_indices.push_back(uint32_t(i));
    };
    if (!offsets.is_none()) {
        py::array fi = py::array::ensure(F);
        py::array fo = py::array::ensure(offsets);
        if (!fi || !fo) throw py::type_error("face_indices and face_offsets must be arrays");
        check_numeric(fi, "face_indices", true);
        check_numeric(fo, "face_offsets", true);
        IndexArray idx = fi, off = fo;
        if (off.ndim() != 1 || off.size() < 1 || off.at(0) != 0 || off.at(off.size() - 1) != idx.size())
            throw py::value_error("face_offsets must be 1-D, start at 0 and end at len(face_indices)");
        for (py::ssize_t k = 0; k < idx.size(); ++k) append_index(idx.data()[k]);
        for (py::ssize_t k = 0; k < off.size(); ++k) {
            if (k && off.data()[k] < off.data()[k - 1] + 3) throw py::value_error("every face needs at least 3 vertices (face_offsets)");
            a.face_offsets.push_back(uint32_t(off.data()[k]));
        }
        return a;
    }
    py::array fa = py::array::ensure(F);
    if (!fa) throw py::type_error("faces must be an (f, k) integer array");
    check_numeric(fa, "faces", true);
    if (fa.ndim() != 2 || fa.shape(1) < 3)
        throw py::value_error("faces must have shape (f, k) with k >= 3, got " + std::string(py::str(fa.attr("shape"))));
    IndexArray f = fa;
    const py::ssize_t k = f.shape(1);
    a.face_offsets.push_back(0);
    for (py::ssize_t r = 0; r < f.shape(0); ++r) {
        for (py::ssize_t c = 0; c < k; ++c) append_index(f.at(r, c));
        a.face_offsets.push_back(uint32_t(a.face_indices.size()));
    }
    if (f.shape(0) == 0) a.face_offsets.clear();
    return a;
}

// with_repairs: an object's info, with what its load repaired.
py::dict info_dict(const MeshInfo& i, bool with_repairs) {
    py::dict d;
    d["vertices"] = i.vertices;
    d["edges"] = i.edges;
    d["faces"] = i.faces;
    d["bbox"] = py::make_tuple(py::make_tuple(i.bbox_min[0], i.bbox_min[1], i.bbox_min[2]),
                               py::make_tuple(i.bbox_max[0], i.bbox_max[1], i.bbox_max[2]));
    d["area"] = i.area;
    d["volume"] = i.volume ? py::object(py::float_(*i.volume)) : py::none();
    d["components"] = i.components;
    d["boundary_loops"] = i.boundary_loops;
    d["genus"] = i.genus ? py::object(py::int_(*i.genus)) : py::none();
    d["non_manifold_edges"] = i.non_manifold_edges;
    d["non_manifold_vertices"] = i.non_manifold_vertices;
    d["unreferenced_vertices"] = i.unreferenced_vertices;
    if (with_repairs) {
        py::dict r;
        r["split_vertices"] = i.load_repairs.split_vertices;
        r["dropped_faces"] = i.load_repairs.dropped_faces;
        r["split_polygons"] = i.load_repairs.split_polygons;
        d["load_repairs"] = r;
    }
    return d;
}

// The object, alive, with its mesh built: a loaded mesh builds on first
// use, a C++ loop that runs without the GIL.
template <class Obj>
Obj& built(Obj& o) {
    alive(o);
    if (!o.is_built()) {
        py::gil_scoped_release nogil;
        o.mesh();
    }
    return o;
}

template <class Obj>
struct SelectionView {
    std::shared_ptr<Obj> obj;
};

// The owner of a view of a mesh's arrays: its storage, which the view keeps
// alive, so a view held across a topology change (which gives the object
// new storage) still reads valid memory, the old arrays; and the
// recorder's watch of the array, so writes through the view are recorded.
template <class Obj>
py::capsule storage_owner(const std::shared_ptr<Obj>& o, const std::string& slot) {
    return watched_owner(o, slot, o->shared_mesh());
}

// A read-only view of one of the cached index arrays, keeping the cache alive.
py::array index_view(std::shared_ptr<const FaceIndexArrays> cache, const std::vector<int32_t>& vec,
                     std::vector<py::ssize_t> shape) {
    py::capsule owner(new std::shared_ptr<const FaceIndexArrays>(std::move(cache)),
                      [](void* p) { delete static_cast<std::shared_ptr<const FaceIndexArrays>*>(p); });
    return view(const_cast<int32_t*>(vec.data()), std::move(shape), owner, false);
}

template <class Obj>
py::array cached_indices(std::shared_ptr<Obj> self, bool offsets) {
    auto cache = built(*self).face_index_arrays();
    auto& vec = offsets ? cache->offsets : cache->indices;
    return index_view(cache, vec, {py::ssize_t(vec.size())});
}

template <class Obj>
void set_mask(Obj& o, size_t n, py::array values, const char* part) {
    set_array(o, std::string("selection.") + part, mask_values(values, n, std::string("selection.") + part));  // recorded as the mask itself (encoded compactly)
}

// values as a C-contiguous array of T with `width` columns (forcecast), rows checked.
template <class T>
NdArray rows_of(const py::array& values, size_t rows, std::initializer_list<py::ssize_t> widths, const char* what) {
    py::array_t<T, py::array::c_style | py::array::forcecast> a = values;
    bool ok = a.ndim() == 2 && size_t(a.shape(0)) == rows && std::find(widths.begin(), widths.end(), a.shape(1)) != widths.end();
    if (!ok) {
        std::string w;
        for (auto x : widths) w += (w.empty() ? "" : " or ") + std::to_string(x);
        throw py::value_error(std::string(what) + " must have shape (" + std::to_string(rows) + ", " + w + "), got " +
                              std::string(py::str(values.attr("shape"))));
    }
    return to_array(a);
}

// (n, 3) colors get alpha 1; uint8 ones are scaled to 0..1 (color_values.h).
NdArray rgba_of(const py::array& values, size_t rows, const char* what) {
    NdArray c = rows_of<float>(color_values(values, what), rows, {3, 4}, what);
    if (c.shape[1] == 4) return c;
    auto v = c.values<float>();
    std::vector<float> out(rows * 4, 1.0f);
    for (size_t i = 0; i < rows; ++i) std::copy_n(&v[i * 3], 3, &out[i * 4]);
    return NdArray::copy_of(out.data(), {int64_t(rows), 4});
}

template <class Obj>
void bind_mesh(py::module_& m, const char* name, const char* doc) {
    using Sel = SelectionView<Obj>;
    std::string sel_name = std::string(name) + "Selection";
    py::class_<Sel>(m, sel_name.c_str(), "Selection masks as writable numpy bool views of the mesh's own storage.")
        .def_property(
            "vertices", [](Sel& s) { auto& o = built(*s.obj); return bool_view(o.vertex_selection_data(), py::ssize_t(o.mesh().n_vertices()), storage_owner(s.obj, "selection.vertices")); },
            [](Sel& s, py::array v) { auto& o = built(*s.obj); set_mask(o, o.mesh().n_vertices(), v, "vertices"); })
        .def_property(
            "edges", [](Sel& s) { auto& o = built(*s.obj); return bool_view(o.edge_selection_data(), py::ssize_t(o.mesh().n_edges()), storage_owner(s.obj, "selection.edges")); },
            [](Sel& s, py::array v) { auto& o = built(*s.obj); set_mask(o, o.mesh().n_edges(), v, "edges"); })
        .def_property(
            "halfedges", [](Sel& s) { auto& o = built(*s.obj); return bool_view(o.halfedge_selection_data(), py::ssize_t(o.mesh().n_halfedges()), storage_owner(s.obj, "selection.halfedges")); },
            [](Sel& s, py::array v) { auto& o = built(*s.obj); set_mask(o, o.mesh().n_halfedges(), v, "halfedges"); })
        .def_property(
            "faces", [](Sel& s) { auto& o = built(*s.obj); return bool_view(o.face_selection_data(), py::ssize_t(o.mesh().n_faces()), storage_owner(s.obj, "selection.faces")); },
            [](Sel& s, py::array v) { auto& o = built(*s.obj); set_mask(o, o.mesh().n_faces(), v, "faces"); });

    py::class_<Obj, DataObject, std::shared_ptr<Obj>> cls(m, name, doc);
    cls.def(py::init<>(), "An empty mesh.")
        .def_static(
            "from_arrays",
            [](py::array V, py::object F) {
                MeshArrays a = arrays_from_python(V, F, py::none());
                if constexpr (std::is_same_v<Obj, TriangleMeshObject>) {
                    if (!a.all_triangles()) throw py::value_error("TriangleMesh.from_arrays needs faces of shape (f, 3)");
                    return std::shared_ptr<Obj>(build_triangle_mesh(a));
                } else {
                    return std::shared_ptr<Obj>(build_poly_mesh(a));
                }
            },
            py::arg("vertices"), py::arg("faces"),
            "Builds a mesh from vertices (n, 3) float and faces (f, k) int. Copies the data.")
        .def_static(
            "from_csr",
            [](py::array V, py::object indices, py::object offsets) {
                MeshArrays a = arrays_from_python(V, indices, offsets);
                if constexpr (std::is_same_v<Obj, TriangleMeshObject>) {
                    if (!a.all_triangles()) throw py::value_error("TriangleMesh.from_csr needs triangles (every offset step 3)");
                    return std::shared_ptr<Obj>(build_triangle_mesh(a));
                } else {
                    return std::shared_ptr<Obj>(build_poly_mesh(a));
                }
            },
            py::arg("vertices"), py::arg("face_indices"), py::arg("face_offsets"),
            "Builds a mesh from vertices and faces in CSR form (mixed valences). Copies the data.")
        .def_property_readonly("n_vertices", [](Obj& o) { return built(o).mesh().n_vertices(); })
        .def_property_readonly("n_edges", [](Obj& o) { return built(o).mesh().n_edges(); })
        .def(
            "edge_index",
            [](Obj& o, int64_t a, int64_t b) -> int64_t {
                auto& mesh = built(o).mesh();
                int64_t n = int64_t(mesh.n_vertices());
                for (int64_t v : {a, b})
                    if (v < 0 || v >= n) throw py::index_error("vertex " + std::to_string(v) + " out of range [0, " + std::to_string(n) + ")");
                auto h = mesh.find_halfedge(OpenMesh::VertexHandle(int(a)), OpenMesh::VertexHandle(int(b)));
                return h.is_valid() ? int64_t(mesh.edge_handle(h).idx()) : -1;
            },
            py::arg("a"), py::arg("b"), "Index of the edge between vertices a and b, or -1 when they are not adjacent.")
        .def_property_readonly("n_faces", [](Obj& o) { return alive(o).n_faces(); })
        .def_property_readonly(
            "is_built", [](Obj& o) { return alive(o).is_built(); },
            "False while a loaded mesh holds only its file's arrays: its halfedge structure is built on first use "
            "(n_faces, bounding box and info() do not build it).")
        .def_property_readonly(
            "points",
            [](std::shared_ptr<Obj> self) {
                auto& mesh = built(*self).mesh();
                double* p = mesh.n_vertices() ? const_cast<double*>(mesh.points()[0].data()) : nullptr;
                return view(p, {py::ssize_t(mesh.n_vertices()), 3}, storage_owner(self, "points"));
            },
            "Writable (n, 3) float64 view of the vertex positions (no copy). Writes are recorded (before the next "
            "command); call update(Update.GEOMETRY) to announce them (renderers, normals). "
            "A topology change (decimation, subdivision, its undo) gives the mesh new arrays: a view taken before keeps "
            "the old ones (safe to read, no longer the mesh); take m.points again.")
        .def_property_readonly(
            "vertex_normals",
            [](std::shared_ptr<Obj> self) {
                auto& mesh = built(*self).mesh();
                double* p = mesh.n_vertices() ? const_cast<double*>(mesh.vertex_normals()[0].data()) : nullptr;
                return view(p, {py::ssize_t(mesh.n_vertices()), 3}, storage_owner(self, "vertex_normals"));
            },
            "Writable (n, 3) float64 view of the vertex normals.")
        .def_property_readonly(
            "face_normals",
            [](std::shared_ptr<Obj> self) {
                auto& mesh = built(*self).mesh();
                auto& vec = mesh.property(mesh.face_normals_pph()).data_vector();
                double* p = vec.empty() ? nullptr : vec[0].data();
                return view(p, {py::ssize_t(mesh.n_faces()), 3}, storage_owner(self, "face_normals"));
            },
            "Writable (f, 3) float64 view of the face normals.")
        .def_property_readonly(
            "vertex_colors",
            [](std::shared_ptr<Obj> self) -> py::object {
                auto& mesh = built(*self).mesh();
                if (!mesh.has_vertex_colors()) return py::none();
                float* p = mesh.n_vertices() ? const_cast<float*>(mesh.vertex_colors()[0].data()) : nullptr;
                return view(p, {py::ssize_t(mesh.n_vertices()), 4}, storage_owner(self, "vertex_colors"));
            },
            "Writable (n, 4) float32 RGBA view, or None when the mesh has no vertex colors.")
        .def_property_readonly(
            "face_colors",
            [](std::shared_ptr<Obj> self) -> py::object {
                auto& mesh = built(*self).mesh();
                if (!mesh.has_face_colors()) return py::none();
                auto& vec = mesh.property(mesh.face_colors_pph()).data_vector();
                float* p = vec.empty() ? nullptr : vec[0].data();
                return view(p, {py::ssize_t(mesh.n_faces()), 4}, storage_owner(self, "face_colors"));
            },
            "Writable (f, 4) float32 RGBA view, or None when the mesh has no face colors.")
        .def_property_readonly(
            "texcoords",
            [](std::shared_ptr<Obj> self) -> py::object {
                auto& mesh = built(*self).mesh();
                if (!mesh.has_vertex_texcoords2D()) return py::none();
                auto& vec = mesh.property(mesh.vertex_texcoords2D_pph()).data_vector();
                float* p = vec.empty() ? nullptr : vec[0].data();
                return view(p, {py::ssize_t(mesh.n_vertices()), 2}, storage_owner(self, "texcoords"));
            },
            "Writable (n, 2) float32 view of the vertex texture coordinates, or None when the mesh has none.")
        .def(
            "set_texcoords",
            [](Obj& o, py::array uv) { set_array(o, "texcoords", rows_of<float>(uv, built(o).mesh().n_vertices(), {2}, "texcoords")); },
            py::arg("uv"), "Copies (n, 2) vertex texture coordinates into the mesh (recorded).")
        .def_property_readonly(
            "corner_texcoords",
            [](std::shared_ptr<Obj> self) -> py::object {
                auto& mesh = built(*self).mesh();
                if (!mesh.has_halfedge_texcoords2D()) return py::none();
                py::array_t<float> out({py::ssize_t(n_face_corners(mesh)), py::ssize_t(2)});
                float* p = out.mutable_data();
                for (auto fh : mesh.faces())
                    for (auto h : mesh.fh_range(fh)) *p++ = mesh.texcoord2D(h)[0], *p++ = mesh.texcoord2D(h)[1];
                return py::object(std::move(out));
            },
            "(corners, 2) float32 copy of the per-corner texture coordinates (texture seams: OpenMesh's halfedge "
            "texcoords), in the order of the faces' vertices (faces / face_indices), or None.")
        .def(
            "set_corner_texcoords",
            [](Obj& o, py::array uv) {
                auto& mesh = built(o).mesh();
                const size_t corners = n_face_corners(mesh);
                set_array(o, "corner_texcoords", rows_of<float>(uv, corners, {2}, "corner texcoords (one row per face corner)"));
            },
            py::arg("uv"), "Copies (corners, 2) per-corner texture coordinates, in the order of corner_texcoords, into the mesh (recorded).")
        .def(
            "set_vertex_colors",
            [](Obj& o, py::array c) { set_array(o, "vertex_colors", rgba_of(c, built(o).mesh().n_vertices(), "vertex colors")); },
            py::arg("colors"), "Copies (n, 3) or (n, 4) colors into the mesh (recorded): float in 0..1, or uint8 in 0..255 (divided by 255).")
        .def(
            "set_face_colors",
            [](Obj& o, py::array c) { set_array(o, "face_colors", rgba_of(c, built(o).mesh().n_faces(), "face colors")); },
            py::arg("colors"), "Copies (f, 3) or (f, 4) colors into the mesh (recorded): float in 0..1, or uint8 in 0..255 (divided by 255).")
        .def(
            "set_points",
            [](Obj& o, py::array P) {
                check_numeric(P, "points", false);
                set_array(o, "points", rows_of<double>(P, built(o).mesh().n_vertices(), {3}, "points"));
            },
            py::arg("points"),
            "Copies (n, 3) positions into the mesh and announces GEOMETRY (recorded). The normals stay as they are: "
            "update_normals() recomputes them.")
        .def(
            "update_normals", [](Obj& o) { announce(built(o), UpdateType::Geometry); },
            "Recomputes face and vertex normals from the positions: the same as update(Update.GEOMETRY) (recorded as that).")
        .def_property_readonly(
            "face_offsets", [](std::shared_ptr<Obj> self) { return cached_indices(self, true); },
            "CSR offsets (f + 1,) int32 into face_indices; read-only, cached per topology version.")
        .def_property_readonly(
            "face_indices", [](std::shared_ptr<Obj> self) { return cached_indices(self, false); },
            "CSR vertex indices of all faces, int32; read-only, cached per topology version.")
        .def(
            "faces_padded",
            [](std::shared_ptr<Obj> self, int fill) {
                auto cache = built(*self).face_index_arrays();
                size_t nf = cache->offsets.size() - 1, width = 0;
                for (size_t f = 0; f < nf; ++f) width = std::max(width, size_t(cache->offsets[f + 1] - cache->offsets[f]));
                py::array_t<int32_t> out({py::ssize_t(nf), py::ssize_t(width)});
                auto r = out.mutable_unchecked<2>();
                for (size_t f = 0; f < nf; ++f)
                    for (size_t k = 0; k < width; ++k) {
                        int32_t b = cache->offsets[f], e = cache->offsets[f + 1];
                        r(f, k) = int32_t(k) < e - b ? cache->indices[size_t(b) + k] : fill;
                    }
                return out;
            },
            py::arg("fill") = -1, "(f, max_valence) int32 copy, short faces padded with fill.")
        .def_property_readonly(
            "vertex_map",
            [](Obj& o) -> py::object {
                auto map = mesh_vertex_map(built(o));
                if (!map) return py::none();
                return py::array_t<int32_t>(py::ssize_t(map->size()), map->data());
            },
            "For a mesh extracted from another object (a volume mesh's boundary): (n,) int32, each vertex's index "
            "there (a copy); None for other meshes.")
        .def_property_readonly("selection", [](std::shared_ptr<Obj> self) { alive(*self); return Sel{self}; },
                               "Vertex, edge, halfedge and face selection masks (writable bool views).")
        .def(
            "info",
            [](std::shared_ptr<Obj> self) {
                const Obj& o = alive(*self);
                MeshInfo info;
                {
                    py::gil_scoped_release nogil;  // may build a pending mesh
                    info = mesh_object_info(o);
                }
                return info_dict(info, true);
            },
            "The mesh as it is (vertices, edges, faces agree with n_vertices, n_edges, n_faces): bbox, area, volume "
            "(closed meshes), components, boundary loops, genus; non-manifold edges and vertices of the file's "
            "connectivity (vertices the load had to split count, see load_repairs); load_repairs: what reading "
            "the file changed (split_vertices, dropped_faces, split_polygons). A pending mesh that its build keeps "
            "as it is answers without building.");

    if constexpr (std::is_same_v<Obj, TriangleMeshObject>) {
        cls.def_property_readonly(
            "faces",
            [](std::shared_ptr<Obj> self) {
                auto cache = built(*self).face_index_arrays();
                return index_view(cache, cache->indices, {py::ssize_t(cache->indices.size() / 3), 3});
            },
            "(f, 3) int32 vertex indices, read-only, cached per topology version.");
    }
}

}  // namespace

void bind_types(py::module_& m) {
    bind_mesh<TriangleMeshObject>(m, "TriangleMesh", "Triangle mesh (OpenMesh TriMesh, double-precision points).");
    bind_mesh<PolyMeshObject>(m, "PolyMesh", "Polygon mesh (OpenMesh PolyMesh, double-precision points).");
    m.def("mesh_info_from_arrays",
          [](py::array V, py::object F, py::object offsets) {
              MeshArrays a = arrays_from_python(V, F, offsets);
              MeshInfo info;
              {
                  py::gil_scoped_release nogil;
                  info = compute_mesh_info(a);
              }
              return info_dict(info, false);
          },
          py::arg("vertices"), py::arg("faces"), py::arg("face_offsets") = py::none(),
          "mesh info of raw arrays (faces (f,k), or CSR indices + offsets).");
    m.def("set_thread_limit", &set_thread_limit, py::arg("n"),
          "Caps the threads of the parallel kernels (TBB) in this process at n; 0 lifts the cap.");
    m.def("thread_limit", &thread_limit, "The threads the parallel kernels may use now.");
}

}  // namespace of::py_bind
