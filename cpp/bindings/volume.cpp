// Bindings of cpp/types/volume: VolumeMesh (polyhedral), TetrahedralMesh and
// HexahedralMesh with numpy views of their points, cells and topology
// arrays, per-entity properties, selection masks and the kernels.
#include <cstring>

#include "openflipper/bindings/bindings.h"
#include "openflipper/bindings/mask_values.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/volume/cell_geometry.h"
#include "openflipper/types/volume/volume_boundary.h"
#include "openflipper/types/volume/volume_encode.h"
#include "openflipper/types/volume/volume_info.h"
#include "openflipper/types/volume/volume_view.h"

namespace of::py_bind {

namespace {

using namespace volume;
using VM = VolumeMeshObject;
using IntIn = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;
using RealIn = py::array_t<double, py::array::c_style | py::array::forcecast>;

template <class T>
py::capsule owner_of(std::shared_ptr<T> p) {
    return py::capsule(new std::shared_ptr<T>(std::move(p)), [](void* q) { delete static_cast<std::shared_ptr<T>*>(q); });
}

// A read-only int32 view of an array inside an immutable owner (a topology build).
template <class Owner>
py::array index_view(std::shared_ptr<const Owner> owner, const IndexArray& a, std::vector<py::ssize_t> shape) {
    return view(const_cast<int32_t*>(a.data()), std::move(shape), owner_of(std::move(owner)), false);
}

VM& live(VM& o) { return alive(o); }

// Runs the topology builds without the GIL (they run in parallel and may take a while).
std::shared_ptr<const Faces> faces_of(VM& o) {
    live(o);
    py::gil_scoped_release nogil;
    return o.faces();
}
std::shared_ptr<const Edges> edges_of(VM& o) {
    live(o);
    py::gil_scoped_release nogil;
    return o.edges();
}
std::shared_ptr<const Adjacency> adjacency_of(VM& o) {
    live(o);
    py::gil_scoped_release nogil;
    return o.adjacency();
}

// Any array-like as a numpy array (lists and tuples too).
py::array as_array(py::handle h) { return py::module_::import("numpy").attr("asarray")(h); }

PointArray points_from(py::handle h) {
    py::array P = as_array(h);
    if (P.ndim() != 2 || P.shape(1) != 3) throw py::value_error("points must have shape (n, 3), got " + std::string(py::str(P.attr("shape"))));
    const char k = P.dtype().kind();
    if (k != 'f' && k != 'i' && k != 'u') throw py::type_error("points must be a float array, got dtype " + std::string(py::str(P.dtype())));
    RealIn p = P;
    return PointArray(p.data(), p.data() + p.size());
}

IndexArray indices_from(py::handle h, const char* what, int64_t limit) {
    py::array a = as_array(h);
    if (a.size() == 0) return {};
    if (a.dtype().kind() != 'i' && a.dtype().kind() != 'u')
        throw py::type_error(std::string(what) + " must be an integer array");
    IntIn v = a;
    IndexArray out(size_t(v.size()));
    for (py::ssize_t i = 0; i < v.size(); ++i) {
        const int64_t x = v.data()[i];
        if (x < 0 || (limit >= 0 && x >= limit))
            throw py::index_error(std::string(what) + ": index " + std::to_string(x) + " out of range [0, " + std::to_string(limit) + ")");
        out[size_t(i)] = int32_t(x);
    }
    return out;
}

// CSR arrays from a list of index sequences.
void csr_from_lists(py::handle lists, const char* what, int64_t limit, IndexArray& offsets, IndexArray& values) {
    offsets.assign(1, 0);
    values.clear();
    for (py::handle item : lists) {
        IndexArray row = indices_from(item, what, limit);
        values.insert(values.end(), row.begin(), row.end());
        offsets.push_back(int32_t(values.size()));
    }
}

template <class T>
std::shared_ptr<T> with_points_and_cells(py::handle P, py::handle cells, CellType shape, const char* type) {
    py::array C = as_array(cells);
    if (C.ndim() != 2 || C.shape(1) != cell_shape(shape)->n_vertices)
        throw py::value_error(std::string(type) + ".from_arrays: cells must have shape (c, " + std::to_string(cell_shape(shape)->n_vertices) +
                              "), got " + std::string(py::str(C.attr("shape"))));
    auto o = std::make_shared<T>();
    o->points() = points_from(P);
    CellVertices cv;
    cv.shape = shape;
    cv.vertices = indices_from(C, "cells", int64_t(o->n_vertices()));
    o->set_cells(std::move(cv));
    return o;
}

// vm.properties.<entity>: a dict-like view of one entity's properties.
struct PropertyMap {
    std::shared_ptr<VM> obj;
    Entity entity;
    Property& get(const std::string& name) const {
        Property* p = live(*obj).properties().find(entity, name);
        if (!p) {
            std::string known;
            for (const auto& n : obj->properties().names(entity)) known += (known.empty() ? "" : ", ") + n;
            throw py::key_error("no " + std::string(entity_plural(entity)) + " property '" + name + "' (has: " + (known.empty() ? "none" : known) + ")");
        }
        return *p;
    }
};

struct PropertyAccess {
    std::shared_ptr<VM> obj;
};

struct Selection {
    std::shared_ptr<VM> obj;
};

// A writable view of a property, watched by the recorder as "property.<entity>.<name>".
py::array property_view(const PropertyMap& m, Property& p) {
    std::vector<py::ssize_t> shape{py::ssize_t(p.count())};
    if (p.components != 1) shape.push_back(py::ssize_t(p.components));
    std::vector<py::ssize_t> strides(shape.size());
    py::ssize_t step = py::ssize_t(dtype_size(p.dtype));
    for (size_t i = shape.size(); i-- > 0;) strides[i] = step, step *= shape[i];
    static std::byte dummy[8] = {};
    return py::array(py::dtype(dtype_name(p.dtype)), shape, strides, p.bytes->empty() ? dummy : p.data(),
                     watched_owner(m.obj, property_slot(m.entity, p.name), p.bytes));
}

py::dict info_dict(const VolumeInfo& i) {
    py::dict d;
    for (const auto& [k, v] : volume_info_dict(i)) {
        if (k.rfind("bbox_", 0) == 0) continue;
        d[py::str(k)] = from_value(std::visit([](const auto& x) { return Value(x); }, v), nullptr);
    }
    d["bbox"] = py::make_tuple(py::make_tuple(i.bbox.min[0], i.bbox.min[1], i.bbox.min[2]),
                               py::make_tuple(i.bbox.max[0], i.bbox.max[1], i.bbox.max[2]));
    return d;
}

py::array double_array(const std::vector<double>& v) { return py::array_t<double>(py::ssize_t(v.size()), v.data()); }

}  // namespace

void bind_volume(py::module_& m) {
    py::class_<PropertyMap>(m, "VolumePropertyMap", "The properties of one entity kind: a dict of writable numpy views.")
        .def("__getitem__", [](PropertyMap& pm, const std::string& name) { return property_view(pm, pm.get(name)); })
        .def(
            "__setitem__",
            [](PropertyMap& pm, const std::string& name, py::array values) {
                set_array(live(*pm.obj), property_slot(pm.entity, name), to_array(values));
            },
            "Adds or replaces a property (copies the array; recorded).")
        .def("__delitem__", [](PropertyMap& pm, const std::string& name) {
            pm.get(name);
            if (Scene* s = pm.obj->scene()) {  // a registered function: recorded and undoable
                py::gil_scoped_release nogil;
                FunctionRegistry::instance().call(*s, "volume", "remove_property", {},
                                                  {{"obj", ObjectRef{pm.obj->id()}}, {"entity", std::string(entity_plural(pm.entity))}, {"property", name}});
            } else {
                pm.obj->properties().remove(pm.entity, name);
            }
        })
        .def("__contains__", [](PropertyMap& pm, const std::string& name) { return live(*pm.obj).properties().find(pm.entity, name) != nullptr; })
        .def("__len__", [](PropertyMap& pm) { return live(*pm.obj).properties().of(pm.entity).size(); })
        .def("__iter__", [](PropertyMap& pm) { return py::iter(py::cast(live(*pm.obj).properties().names(pm.entity))); })
        .def("keys", [](PropertyMap& pm) { return live(*pm.obj).properties().names(pm.entity); })
        .def("items", [](PropertyMap& pm) {
            py::list out;
            for (auto& p : live(*pm.obj).properties().of(pm.entity)) out.append(py::make_tuple(p.name, property_view(pm, p)));
            return out;
        })
        .def("__repr__", [](PropertyMap& pm) {
            std::string s = std::string("<") + entity_plural(pm.entity) + " properties:";
            for (auto& n : live(*pm.obj).properties().names(pm.entity)) s += " '" + n + "'";
            return s + ">";
        });

    auto access = py::class_<PropertyAccess>(m, "VolumeProperties",
                                             "Properties per entity: vm.properties.cells['medit:ref'] (writable numpy views).");
    for (int i = 0; i < kEntityCount; ++i) {
        const Entity e = Entity(i);
        access.def_property_readonly(entity_plural(e), [e](PropertyAccess& a) { return PropertyMap{a.obj, e}; });
    }

    auto sel = py::class_<Selection>(m, "VolumeSelection", "Selection masks as writable numpy bool views.");
    for (Entity e : {Entity::Vertex, Entity::Edge, Entity::Face, Entity::Cell}) {
        sel.def_property(
            entity_plural(e),
            [e](Selection& s) {
                VM& o = live(*s.obj);
                uint8_t* data;
                {
                    py::gil_scoped_release nogil;
                    data = o.selection_data(e);
                }
                return bool_view(data, py::ssize_t(o.entity_count(e)), watched_owner(s.obj, std::string("selection.") + entity_plural(e), s.obj));
            },
            [e](Selection& s, py::array v) {
                VM& o = live(*s.obj);
                const size_t n = o.entity_count(e);
                set_array(o, std::string("selection.") + entity_plural(e), mask_values(v, n, std::string("selection.") + entity_plural(e)));  // recorded as the mask itself
            });
    }

    py::class_<VM, DataObject, std::shared_ptr<VM>> vm(
        m, "VolumeMesh",
        "A volume mesh: vertices, cells and the faces and edges between them (OpenVolumeMesh's model). Polyhedral; "
        "TetrahedralMesh and HexahedralMesh are its checked kinds. Faces and edges of cells given by vertices are built "
        "on first use.");
    vm.def(py::init<>(), "An empty polyhedral mesh.")
        .def_static(
            "from_faces",
            [](py::object P, py::object faces, py::object cells) {
                auto o = std::make_shared<VM>();
                o->points() = points_from(P);
                IndexArray fo, fv, co, ch;
                csr_from_lists(faces, "faces", int64_t(o->n_vertices()), fo, fv);
                csr_from_lists(cells, "cells", 2 * int64_t(fo.size() - 1), co, ch);
                std::shared_ptr<const Faces> f;
                try {
                    f = std::make_shared<const Faces>(faces_from_loops(std::move(fo), std::move(fv), std::move(co), std::move(ch), o->n_vertices()));
                } catch (const InvalidInput& e) {
                    throw py::value_error(e.what());
                }
                o->set_faces(std::move(f));
                return o;
            },
            py::arg("points"), py::arg("faces"), py::arg("cells"),
            "A polyhedral mesh from points (n, 3), faces (a list of vertex loops) and cells (a list of half-face lists: "
            "2 f sees face f as listed, 2 f + 1 reversed; a cell's half-faces have their normals, by the right-hand rule, "
            "pointing into it, as in OpenVolumeMesh). Copies the data.")
        .def_static(
            "from_cells",
            [](py::object P, py::object types, py::object offsets, py::object vertices) {
                auto o = std::make_shared<VM>();
                o->points() = points_from(P);
                CellVertices cv;
                IndexArray t = indices_from(types, "cell_types", 256);
                cv.types.assign(t.begin(), t.end());
                cv.offsets = indices_from(offsets, "cell_offsets", -1);
                cv.vertices = indices_from(vertices, "cell_vertices", int64_t(o->n_vertices()));
                if (cv.offsets.empty() || cv.offsets.front() != 0 || size_t(cv.offsets.back()) != cv.vertices.size())
                    throw py::value_error("cell_offsets must start at 0 and end at len(cell_vertices)");
                o->set_cells(std::move(cv));
                return o;
            },
            py::arg("points"), py::arg("cell_types"), py::arg("cell_offsets"), py::arg("cell_vertices"),
            "A mesh of mixed cells given by vertices: VTK cell types (10 tet, 12 hex, 13 wedge in Gmsh's vertex order, "
            "14 pyramid) and CSR vertex lists. Copies the data.")
        .def_property_readonly("n_vertices", [](VM& o) { return live(o).n_vertices(); })
        .def_property_readonly("n_cells", [](VM& o) { return live(o).n_cells(); }, "Number of cells (builds nothing).")
        .def_property_readonly("n_faces", [](VM& o) { return faces_of(o)->n_faces(); }, "Number of faces (builds them on first use).")
        .def_property_readonly("n_halffaces", [](VM& o) { return 2 * faces_of(o)->n_faces(); })
        .def_property_readonly("n_edges", [](VM& o) { return edges_of(o)->n_edges(); }, "Number of edges (builds them on first use).")
        .def_property_readonly("n_halfedges", [](VM& o) { return 2 * edges_of(o)->n_edges(); })
        .def_property_readonly("is_built", [](VM& o) { return live(o).faces_built(); },
                               "Whether the faces (and so the incidences) exist yet; cells given by vertices build them on first use.")
        .def_property_readonly(
            "points",
            [](std::shared_ptr<VM> s) {
                auto pts = live(*s).shared_points();
                return view(pts->data(), {py::ssize_t(pts->size() / 3), 3}, watched_owner(s, "points", pts));
            },
            "Writable (n, 3) float64 view of the vertex positions (no copy; writes are recorded); call "
            "update(Update.GEOMETRY) after writing.")
        .def(
            "set_points",
            [](VM& o, py::object P) {
                PointArray p = points_from(P);
                if (p.size() != live(o).points().size())
                    throw py::value_error("points must have shape (" + std::to_string(o.n_vertices()) + ", 3)");
                set_array(o, "points", NdArray::copy_of(p.data(), {int64_t(o.n_vertices()), 3}));
            },
            py::arg("points"), "Copies (n, 3) positions in and announces GEOMETRY (recorded).")
        .def_property_readonly("edges", [](VM& o) { auto e = edges_of(o); return index_view(e, e->edges, {py::ssize_t(e->n_edges()), 2}); },
                               "(e, 2) int32: each edge's from and to vertex; half-edge 2 e runs from -> to. Read-only.")
        .def_property_readonly("face_offsets", [](VM& o) { auto f = faces_of(o); return index_view(f, f->face_offsets, {py::ssize_t(f->face_offsets.size())}); },
                               "(f + 1,) int32 CSR offsets into face_vertices / face_halfedges.")
        .def_property_readonly("face_vertices", [](VM& o) { auto f = faces_of(o); return index_view(f, f->face_vertices, {py::ssize_t(f->face_vertices.size())}); },
                               "Each face's vertex loop, CSR (half-face 2 f sees it so, 2 f + 1 reversed).")
        .def_property_readonly("face_halfedges", [](VM& o) { auto e = edges_of(o); return index_view(e, e->face_halfedges, {py::ssize_t(e->face_halfedges.size())}); },
                               "Each face's half-edge loop, parallel to face_vertices.")
        .def_property_readonly(
            "faces",
            [](VM& o) {
                auto f = faces_of(o);
                const size_t nf = f->n_faces(), k = nf ? f->face_size(0) : 3;
                if (f->face_vertices.size() != nf * k)
                    throw py::value_error("the faces have different sizes: use face_offsets / face_vertices");
                return index_view(f, f->face_vertices, {py::ssize_t(nf), py::ssize_t(k)});
            },
            "(f, k) int32 vertex loops when every face has k vertices (tets: 3, hexes: 4).")
        .def_property_readonly("cell_offsets", [](VM& o) { auto f = faces_of(o); return index_view(f, f->cell_offsets, {py::ssize_t(f->cell_offsets.size())}); },
                               "(c + 1,) int32 CSR offsets into cell_halffaces.")
        .def_property_readonly("cell_halffaces", [](VM& o) { auto f = faces_of(o); return index_view(f, f->cell_halffaces, {py::ssize_t(f->cell_halffaces.size())}); },
                               "Each cell's half-faces (normals into the cell), CSR.")
        .def_property_readonly("halfface_cells", [](VM& o) { auto f = faces_of(o); return index_view(f, f->halfface_cell, {py::ssize_t(f->halfface_cell.size())}); },
                               "(2 f,) int32: the cell on each half-face, -1 for none. face_cells is the same as (f, 2).")
        .def_property_readonly("face_cells", [](VM& o) { auto f = faces_of(o); return index_view(f, f->halfface_cell, {py::ssize_t(f->n_faces()), 2}); },
                               "(f, 2) int32: the cells on both sides of each face (-1 on the boundary).")
        .def_property_readonly(
            "boundary_halffaces",
            [](VM& o) {
                auto f = faces_of(o);
                std::vector<int32_t> out;
                for (size_t i = 0; i < 2 * f->n_faces(); ++i)
                    if (f->is_boundary_halfface(int32_t(i))) out.push_back(int32_t(i));
                return py::array_t<int32_t>(py::ssize_t(out.size()), out.data());
            },
            "The free half-faces of the boundary (no cell on their side, one on the other; normals out of the volume), ascending (a copy).")
        .def_property_readonly(
            "cell_vertex_offsets",
            [](VM& o) {
                IndexArray off, v;
                cell_vertex_sets(*faces_of(o), off, v);
                return py::array_t<int32_t>(py::ssize_t(off.size()), off.data());
            },
            "CSR offsets of cell_vertex_lists (a copy).")
        .def_property_readonly(
            "cell_vertex_lists",
            [](VM& o) {
                IndexArray off, v;
                cell_vertex_sets(*faces_of(o), off, v);
                return py::array_t<int32_t>(py::ssize_t(v.size()), v.data());
            },
            "Each cell's vertices, every one once, in the order its half-faces reach them (CSR, a copy).")
        .def_property_readonly("vertex_cell_offsets", [](VM& o) { auto a = adjacency_of(o); return index_view(a, a->vertex_cell_offsets, {py::ssize_t(a->vertex_cell_offsets.size())}); })
        .def_property_readonly("vertex_cells", [](VM& o) { auto a = adjacency_of(o); return index_view(a, a->vertex_cells, {py::ssize_t(a->vertex_cells.size())}); },
                               "The cells around each vertex (CSR with vertex_cell_offsets), ascending.")
        .def_property_readonly("edge_face_offsets", [](VM& o) { auto a = adjacency_of(o); return index_view(a, a->edge_face_offsets, {py::ssize_t(a->edge_face_offsets.size())}); })
        .def_property_readonly("edge_faces", [](VM& o) { auto a = adjacency_of(o); return index_view(a, a->edge_faces, {py::ssize_t(a->edge_faces.size())}); },
                               "The faces around each edge (CSR with edge_face_offsets), ascending.")
        .def_property_readonly(
            "surface_elements",
            [](std::shared_ptr<VM> s) {
                const SurfaceElements& se = live(*s).surface_elements();
                return py::make_tuple(py::array_t<int32_t>(py::ssize_t(se.offsets.size()), se.offsets.data()),
                                      py::array_t<int32_t>(py::ssize_t(se.vertices.size()), se.vertices.data()));
            },
            "(offsets, vertices): the face-like elements the file listed besides its cells (Medit triangles, Gmsh 2-D "
            "elements), CSR, a copy. Their properties are in properties.surface_elements.")
        .def_property_readonly(
            "group_names",
            [](VM& o) {
                py::list out;
                for (const auto& g : live(o).group_names()) out.append(py::make_tuple(g.dim, g.id, g.name));
                return out;
            },
            "(dim, id, name) of the file's named groups (Gmsh physical names, Abaqus element sets).")
        .def_property_readonly("properties", [](std::shared_ptr<VM> s) { live(*s); return PropertyAccess{s}; },
                               "Per-entity properties: properties.vertices, .edges, .halfedges, .faces, .halffaces, .cells, "
                               ".mesh, .surface_elements, each a dict of writable numpy views.")
        .def_property_readonly("selection", [](std::shared_ptr<VM> s) { live(*s); return Selection{s}; },
                               "Vertex, edge, face and cell selection masks (writable bool views).")
        .def_property_readonly(
            "cut_plane",
            [](VM& o) -> py::object {
                const CutPlane* c = live(o).cut_plane();
                if (!c) return py::none();
                return py::make_tuple(py::make_tuple(c->point[0], c->point[1], c->point[2]),
                                      py::make_tuple(c->normal[0], c->normal[1], c->normal[2]));
            },
            "((px, py, pz), (nx, ny, nz)) of the cut plane set by scene.plugins.volume.cut, or None.")
        .def(
            "cut_sides",
            [](VM& o) {
                std::vector<CutSide> s;
                {
                    py::gil_scoped_release nogil;
                    s = classify_cells(live(o));
                }
                py::array_t<uint8_t> out(py::ssize_t(s.size()));
                std::memcpy(out.mutable_data(), s.data(), s.size());
                return out;
            },
            "(c,) uint8: 0 kept, 1 cut (crossed by the plane), 2 removed by the cut plane.")
        .def_property_readonly(
            "cell_colors",
            [](std::shared_ptr<VM> s) -> py::object {
                auto& c = live(*s).cell_colors();
                if (c.empty()) return py::none();
                return view(c.data(), {py::ssize_t(c.size() / 4), 4}, watched_owner(s, "cell_colors", s));
            },
            "(c, 4) float32 RGBA view of the cell colors, or None.")
        .def_property_readonly("colored_by", [](VM& o) { return live(o).colored_by(); }, "What the cell colors show ('quality:radius_ratio', ...).")
        .def(
            "cell_volumes",
            [](VM& o) {
                std::vector<double> v;
                {
                    py::gil_scoped_release nogil;
                    v = cell_volumes(live(o));
                }
                return double_array(v);
            },
            "(c,) float64 signed cell volumes (negative: inverted).")
        .def(
            "quality",
            [](VM& o, const std::string& measure) {
                const Quality q = measure == "auto" ? default_quality(live(o)) : parse_quality(measure);
                std::vector<double> v;
                {
                    py::gil_scoped_release nogil;
                    v = cell_quality(live(o), q);
                }
                return double_array(v);
            },
            py::arg("measure") = "auto",
            "(c,) float64 per-cell quality: 'radius_ratio' and 'min_dihedral' (degrees) for tets, 'scaled_jacobian' for "
            "hexes, 'volume'; NaN for cells a measure does not apply to. 'auto' picks by the mesh's kind.")
        .def(
            "cell_centroids",
            [](VM& o) {
                std::vector<double> v;
                {
                    py::gil_scoped_release nogil;
                    v = cell_centroids(live(o));
                }
                py::array_t<double> out({py::ssize_t(v.size() / 3), py::ssize_t(3)});
                std::copy(v.begin(), v.end(), out.mutable_data());
                return out;
            },
            "(c, 3) float64 centroids of each cell's vertices.")
        .def(
            "components",
            [](VM& o) {
                std::vector<int32_t> c;
                {
                    py::gil_scoped_release nogil;
                    c = cell_components(live(o));
                }
                return py::array_t<int32_t>(py::ssize_t(c.size()), c.data());
            },
            "(c,) int32 component of each cell (cells sharing a face are connected), numbered by first cell.")
        .def(
            "boundary_faces",
            [](VM& o, bool triangulate) {
                BoundarySurface s;
                {
                    py::gil_scoped_release nogil;
                    s = extract_boundary(live(o), triangulate);
                }
                const size_t n = s.arrays.n_faces();
                const size_t k = n ? size_t(s.arrays.face_offsets[1] - s.arrays.face_offsets[0]) : 3;
                if (s.arrays.face_indices.size() != n * k)
                    throw py::value_error("boundary faces of different sizes: use triangulate=True");
                py::array_t<int32_t> out({py::ssize_t(n), py::ssize_t(k)});
                int32_t* p = out.mutable_data();
                for (size_t i = 0; i < s.arrays.face_indices.size(); ++i) p[i] = s.vertex_map[s.arrays.face_indices[i]];
                return out;
            },
            py::arg("triangulate") = false,
            "(b, k) int32 loops of the boundary faces in the volume's vertex numbering, normals out of the volume (a copy); "
            "scene.plugins.volume.boundary(vm) makes them a mesh.")
        .def(
            "info",
            [](VM& o) {
                VolumeInfo i;
                {
                    py::gil_scoped_release nogil;
                    i = compute_volume_info(live(o));
                }
                return info_dict(i);
            },
            "Counts, bbox, volume, cell volumes (min, max), inverted and degenerate cells, quality (min, mean, max of "
            "the kind's measure; min dihedral angle for tets), the boundary (faces, area, components, closed), cell "
            "components, manifoldness, unreferenced vertices.");

    py::class_<TetrahedralMeshObject, VM, std::shared_ptr<TetrahedralMeshObject>>(m, "TetrahedralMesh",
                                                                                   "A volume mesh of tetrahedra (VTK's vertex order).")
        .def(py::init<>())
        .def_static(
            "from_arrays",
            [](py::object P, py::object C) { return with_points_and_cells<TetrahedralMeshObject>(P, C, CellType::Tetrahedron, "TetrahedralMesh"); },
            py::arg("points"), py::arg("cells"), "From points (n, 3) and cells (c, 4). Copies the data.")
        .def_property_readonly(
            "cells",
            [](TetrahedralMeshObject& o) {
                auto cv = live(o).shared_cell_vertices();
                return index_view(cv, cv->vertices, {py::ssize_t(cv->n_cells()), 4});
            },
            "(c, 4) int32 vertex indices of the cells, read-only.");

    py::class_<HexahedralMeshObject, VM, std::shared_ptr<HexahedralMeshObject>>(
        m, "HexahedralMesh", "A volume mesh of hexahedra (VTK's vertex order: 0-3 bottom, 4-7 above them).")
        .def(py::init<>())
        .def_static(
            "from_arrays",
            [](py::object P, py::object C) { return with_points_and_cells<HexahedralMeshObject>(P, C, CellType::Hexahedron, "HexahedralMesh"); },
            py::arg("points"), py::arg("cells"), "From points (n, 3) and cells (c, 8). Copies the data.")
        .def_property_readonly(
            "cells",
            [](HexahedralMeshObject& o) {
                auto cv = live(o).shared_cell_vertices();
                return index_view(cv, cv->vertices, {py::ssize_t(cv->n_cells()), 8});
            },
            "(c, 8) int32 vertex indices of the cells, read-only.");
}

}  // namespace of::py_bind
