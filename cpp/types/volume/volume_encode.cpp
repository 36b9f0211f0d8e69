#include "openflipper/types/volume/volume_encode.h"

#include <algorithm>
#include <cstring>

#include "openflipper/core/errors.h"

namespace of::volume {

namespace {

constexpr Entity kSelectable[] = {Entity::Vertex, Entity::Edge, Entity::Face, Entity::Cell};

template <class V>
NdArray ints(const V& v, std::vector<int64_t> shape) {
    return NdArray::copy_of(v.data(), std::move(shape));
}

const NdArray* find(const EncodedObject& e, const std::string& name) {
    auto it = e.arrays.find(name);
    return it == e.arrays.end() ? nullptr : &it->second;
}

IndexArray index_array(const EncodedObject& e, const std::string& name) {
    const NdArray* a = find(e, name);
    if (!a) throw InvalidInput("volume mesh data: the array '" + name + "' is missing");
    IndexArray out(a->size());
    if (a->dtype == DType::Int32) {
        auto v = a->values<int32_t>();
        std::copy(v.begin(), v.end(), out.begin());
    } else if (a->dtype == DType::Int64) {
        auto v = a->values<int64_t>();
        for (size_t i = 0; i < v.size(); ++i) out[i] = int32_t(v[i]);
    } else {
        throw InvalidInput("volume mesh data: '" + name + "' must hold integers, not " + a->describe());
    }
    return out;
}

std::string attribute(const EncodedObject& e, const std::string& key) {
    auto it = e.attributes.find(key);
    if (it == e.attributes.end()) return {};
    if (auto* s = std::get_if<std::string>(&it->second)) return *s;
    return {};
}
double number(const EncodedObject& e, const std::string& key) {
    auto it = e.attributes.find(key);
    if (it == e.attributes.end()) return 0;
    if (auto* d = std::get_if<double>(&it->second)) return *d;
    if (auto* i = std::get_if<int64_t>(&it->second)) return double(*i);
    return 0;
}

}  // namespace

std::unique_ptr<VolumeMeshObject> create_volume_mesh(const std::string& type) {
    if (type == TetrahedralMeshObject::kTypeName) return std::make_unique<TetrahedralMeshObject>();
    if (type == HexahedralMeshObject::kTypeName) return std::make_unique<HexahedralMeshObject>();
    if (type == VolumeMeshObject::kTypeName) return std::make_unique<VolumeMeshObject>();
    throw InvalidInput("'" + type + "' is not a volume mesh type (VolumeMesh, TetrahedralMesh, HexahedralMesh)");
}

EncodedObject encode_volume_mesh(const VolumeMeshObject& vm) {
    EncodedObject e;
    e.type = vm.type_name();
    e.arrays["points"] = NdArray::copy_of(vm.points().data(), {int64_t(vm.n_vertices()), 3});
    if (vm.faces_given()) {
        const auto f = vm.faces();
        e.arrays["face_offsets"] = ints(f->face_offsets, {int64_t(f->face_offsets.size())});
        e.arrays["face_vertices"] = ints(f->face_vertices, {int64_t(f->face_vertices.size())});
        e.arrays["cell_offsets"] = ints(f->cell_offsets, {int64_t(f->cell_offsets.size())});
        e.arrays["cell_halffaces"] = ints(f->cell_halffaces, {int64_t(f->cell_halffaces.size())});
        const auto ed = vm.edges();
        e.arrays["edges"] = ints(ed->edges, {int64_t(ed->n_edges()), 2});
        e.arrays["face_halfedges"] = ints(ed->face_halfedges, {int64_t(ed->face_halfedges.size())});
    } else if (const CellVertices* cv = vm.cell_vertices()) {
        if (cv->uniform()) {
            const int64_t k = cell_shape(cv->shape)->n_vertices;
            e.arrays["cells"] = ints(cv->vertices, {int64_t(cv->n_cells()), k});
            e.attributes["cell_shape"] = int64_t(cv->shape);
        } else {
            e.arrays["cell_types"] = NdArray::copy_of(cv->types.data(), {int64_t(cv->types.size())});
            e.arrays["cell_offsets"] = ints(cv->offsets, {int64_t(cv->offsets.size())});
            e.arrays["cell_vertices"] = ints(cv->vertices, {int64_t(cv->vertices.size())});
        }
    }
    const SurfaceElements& s = vm.surface_elements();
    if (s.size()) {
        e.arrays["surface_offsets"] = ints(s.offsets, {int64_t(s.offsets.size())});
        e.arrays["surface_vertices"] = ints(s.vertices, {int64_t(s.vertices.size())});
    }
    for (int i = 0; i < kEntityCount; ++i)
        for (const Property& p : vm.properties().of(Entity(i))) {
            const std::string key = std::string(entity_plural(Entity(i))) + "." + p.name;
            e.arrays["property." + key] = p.to_array();
            if (!p.file_type.empty()) e.attributes["property_type." + key] = p.file_type;
        }
    for (size_t g = 0; g < vm.group_names().size(); ++g) {
        const auto& n = vm.group_names()[g];
        const std::string k = "group." + std::to_string(g) + ".";
        e.attributes[k + "dim"] = int64_t(n.dim), e.attributes[k + "id"] = int64_t(n.id), e.attributes[k + "name"] = n.name;
    }
    if (const CutPlane* c = vm.cut_plane()) {
        const char* axis = "xyz";
        for (int a = 0; a < 3; ++a) {
            e.attributes[std::string("cut_point_") + axis[a]] = c->point[size_t(a)];
            e.attributes[std::string("cut_normal_") + axis[a]] = c->normal[size_t(a)];
        }
    }
    if (!vm.cell_colors().empty()) {
        e.arrays["cell_colors"] = NdArray::copy_of(vm.cell_colors().data(), {int64_t(vm.cell_colors().size() / 4), 4});
        e.attributes["colored_by"] = vm.colored_by();
    }
    for (Entity s_e : kSelectable) {
        const std::vector<uint8_t>& bytes = vm.selection_mask(s_e);
        const size_t n = bytes.size();
        if (std::find(bytes.begin(), bytes.end(), uint8_t(1)) == bytes.end()) continue;
        e.arrays[std::string("selection.") + entity_plural(s_e)] = NdArray::from_bytes(
            DType::Bool, {int64_t(n)}, std::vector<std::byte>(reinterpret_cast<const std::byte*>(bytes.data()),
                                                                reinterpret_cast<const std::byte*>(bytes.data()) + n));
    }
    return e;
}

std::unique_ptr<DataObject> decode_volume_mesh(const EncodedObject& e) {
    auto vm = create_volume_mesh(e.type);
    const NdArray* points = find(e, "points");
    if (!points || points->dtype != DType::Float64 || points->shape.size() != 2 || points->shape[1] != 3)
        throw InvalidInput("volume mesh data: 'points' must be float64 (n, 3)");
    auto p = points->values<double>();
    vm->points().assign(p.begin(), p.end());
    if (find(e, "face_offsets")) {
        std::shared_ptr<const Faces> faces;
        std::shared_ptr<const Edges> edges;
        if (find(e, "edges")) {
            auto ed = std::make_shared<Edges>();
            ed->edges = index_array(e, "edges");
            ed->face_halfedges = index_array(e, "face_halfedges");
            faces = std::make_shared<const Faces>(faces_from_halfedges(*ed, index_array(e, "face_offsets"), index_array(e, "cell_offsets"),
                                                                       index_array(e, "cell_halffaces"), vm->n_vertices()));
            edges = std::move(ed);
        } else {
            faces = std::make_shared<const Faces>(faces_from_loops(index_array(e, "face_offsets"), index_array(e, "face_vertices"),
                                                                   index_array(e, "cell_offsets"), index_array(e, "cell_halffaces"),
                                                                   vm->n_vertices()));
        }
        vm->set_faces(std::move(faces), std::move(edges));
    } else if (const NdArray* cells = find(e, "cells")) {
        CellVertices cv;
        cv.shape = CellType(int(number(e, "cell_shape")));
        if (!cell_shape(cv.shape) || cells->shape.size() != 2 || cells->shape[1] != cell_shape(cv.shape)->n_vertices)
            throw InvalidInput("volume mesh data: 'cells' does not fit the cell shape " + std::to_string(int(cv.shape)));
        cv.vertices = index_array(e, "cells");
        vm->set_cells(std::move(cv));
    } else if (const NdArray* types = find(e, "cell_types")) {
        CellVertices cv;
        auto t = types->values<uint8_t>();
        cv.types.assign(t.begin(), t.end());
        cv.offsets = index_array(e, "cell_offsets");
        cv.vertices = index_array(e, "cell_vertices");
        vm->set_cells(std::move(cv));
    }
    if (find(e, "surface_offsets")) {
        vm->surface_elements().offsets = index_array(e, "surface_offsets");
        vm->surface_elements().vertices = index_array(e, "surface_vertices");
    }
    for (const auto& [name, a] : e.arrays) {
        if (name.rfind("property.", 0) != 0) continue;
        const size_t dot = name.find('.', 9);
        if (dot == std::string::npos) throw InvalidInput("volume mesh data: bad property array name '" + name + "'");
        const Entity ent = parse_entity(name.substr(9, dot - 9));
        Property& prop = vm->properties().add(ent, name.substr(dot + 1), a);
        if (prop.count() != vm->entity_count(ent))
            throw InvalidInput("volume mesh data: '" + name + "' has " + std::to_string(prop.count()) + " values for " +
                               std::to_string(vm->entity_count(ent)) + " " + entity_plural(ent));
        prop.file_type = attribute(e, "property_type." + name.substr(9));
    }
    for (size_t g = 0;; ++g) {
        const std::string k = "group." + std::to_string(g) + ".";
        if (!e.attributes.count(k + "name")) break;
        vm->group_names().push_back({int(number(e, k + "dim")), int(number(e, k + "id")), attribute(e, k + "name")});
    }
    if (e.attributes.count("cut_normal_x")) {
        CutPlane c;
        const char* axis = "xyz";
        for (int a = 0; a < 3; ++a) {
            c.point[size_t(a)] = number(e, std::string("cut_point_") + axis[a]);
            c.normal[size_t(a)] = number(e, std::string("cut_normal_") + axis[a]);
        }
        vm->set_cut_plane(&c);
    }
    if (const NdArray* colors = find(e, "cell_colors")) {
        auto c = colors->values<float>();
        if (c.size() != 4 * vm->n_cells()) throw InvalidInput("volume mesh data: 'cell_colors' needs 4 floats per cell");
        vm->cell_colors().assign(c.begin(), c.end());
        vm->colored_by() = attribute(e, "colored_by");
    }
    for (Entity s_e : kSelectable) {
        const NdArray* m = find(e, std::string("selection.") + entity_plural(s_e));
        if (!m) continue;
        auto v = m->values<bool>();
        if (v.size() != vm->entity_count(s_e)) throw InvalidInput(std::string("volume mesh data: the selection of ") + entity_plural(s_e) + " has the wrong size");
        uint8_t* dst = vm->selection_data(s_e);
        for (size_t i = 0; i < v.size(); ++i) dst[i] = v[i];
    }
    return vm;
}

std::vector<ArraySlot> volume_array_slots(VolumeMeshObject& vm) {
    std::vector<ArraySlot> slots;
    slots.push_back({"points", vm.points().data(), DType::Float64, {int64_t(vm.n_vertices()), 3}, UpdateType::Geometry});
    // Edge and face masks only once sized: listing the slots builds no topology.
    for (Entity e : kSelectable) {
        const bool sized = e == Entity::Vertex || e == Entity::Cell || !vm.selection_mask(e).empty();
        if (sized)
            slots.push_back({std::string("selection.") + entity_plural(e), vm.selection_data(e), DType::Bool,
                             {int64_t(vm.entity_count(e))}, UpdateType::Selection});
    }
    if (!vm.cell_colors().empty())
        slots.push_back({"cell_colors", vm.cell_colors().data(), DType::Float32, {int64_t(vm.n_cells()), 4}, UpdateType::Color});
    for (int i = 0; i < kEntityCount; ++i)
        for (const std::string& n : vm.properties().names(Entity(i))) {
            Property& p = *vm.properties().find(Entity(i), n);
            std::vector<int64_t> shape{int64_t(p.count())};
            if (p.components != 1) shape.push_back(int64_t(p.components));
            slots.push_back({property_slot(Entity(i), p.name), p.data(), p.dtype, std::move(shape), UpdateType::Color});
        }
    return slots;
}

std::string property_slot(Entity e, const std::string& name) { return std::string("property.") + entity_plural(e) + "." + name; }

void assign_volume_array(VolumeMeshObject& vm, const std::string& name, const NdArray& a) {
    if (name.rfind("property.", 0) == 0) {  // adds or replaces the property
        const size_t dot = name.find('.', 9);
        if (dot == std::string::npos) throw InvalidInput("'" + name + "' is not property.<entity plural>.<name>");
        const Entity e = parse_entity(name.substr(9, dot - 9));
        const size_t n = vm.entity_count(e);
        if (a.shape.empty() || a.shape.size() > 2 || size_t(a.shape[0]) != n)
            throw InvalidInput("a " + std::string(entity_plural(e)) + " property needs " + std::to_string(n) + " rows (shape (" +
                               std::to_string(n) + ",) or (" + std::to_string(n) + ", k)), got " + a.describe());
        Property* old = vm.properties().find(e, name.substr(dot + 1));
        const std::string file_type = old ? old->file_type : std::string();
        vm.properties().add(e, name.substr(dot + 1), a).file_type = file_type;
        return;
    }
    for (Entity e : kSelectable)  // a mask not sized yet is sized (and its topology built) here
        if (name == std::string("selection.") + entity_plural(e)) vm.selection_data(e);
    for (const ArraySlot& s : volume_array_slots(vm)) {
        if (s.name != name) continue;
        if (a.dtype != s.dtype || a.shape != s.shape)
            throw InvalidInput("'" + name + "' needs " + std::string(dtype_name(s.dtype)) + " of its slot's shape, got " + a.describe());
        if (a.nbytes()) std::memcpy(s.data, a.data(), a.nbytes());
        return;
    }
    throw InvalidInput("a " + vm.type_name() + " has no writable array '" + name + "'");
}

}  // namespace of::volume
