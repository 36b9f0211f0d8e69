#include "openflipper/types/volume/volume_mesh.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "openflipper/core/errors.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of {

using namespace volume;

VolumeMeshObject::VolumeMeshObject() : DataObject(kTypeName) {}
VolumeMeshObject::VolumeMeshObject(std::string type_name) : DataObject(std::move(type_name)) {}
VolumeMeshObject::~VolumeMeshObject() = default;

void VolumeMeshObject::check_cells(const CellVertices& cells) const {
    const size_t nc = cells.n_cells();
    if (!cells.uniform()) {
        if (cells.types.size() != nc) throw InvalidInput("cells: " + std::to_string(cells.types.size()) + " types for " + std::to_string(nc) + " cells");
        for (size_t c = 0; c < nc; ++c) {
            const CellShapeInfo* s = cell_shape(cells.types[c]);
            if (!s) throw InvalidInput("cell " + std::to_string(c) + " has the unknown cell type " + std::to_string(cells.types[c]));
            if (cells.cell(c).size() != s->n_vertices)
                throw InvalidInput("cell " + std::to_string(c) + " is a " + s->name + " with " + std::to_string(cells.cell(c).size()) +
                                   " vertices (needs " + std::to_string(s->n_vertices) + ")");
        }
    } else if (!cell_shape(cells.shape) || cells.vertices.size() % cell_shape(cells.shape)->n_vertices) {
        throw InvalidInput("cells: " + std::to_string(cells.vertices.size()) + " vertex indices do not make whole cells");
    }
    if (const CellShapeInfo* want = required_shape()) {
        for (size_t c = 0; c < nc; ++c)
            if (cells.type(c) != want->type)
                throw InvalidInput(std::string("a ") + type_name() + " holds only " + want->name + "s, but cell " + std::to_string(c) +
                                   " is a " + cell_shape(cells.type(c))->name + " (use a VolumeMesh)");
    }
    const size_t nv = n_vertices();
    std::atomic<size_t> bad{cells.vertices.size()};
    volume::detail::parallel_for_each(cells.vertices.size(), [&](size_t i) {
        if (cells.vertices[i] < 0 || size_t(cells.vertices[i]) >= nv) {
            size_t cur = bad.load();
            while (i < cur && !bad.compare_exchange_weak(cur, i)) {
            }
        }
    });
    if (const size_t i = bad.load(); i < cells.vertices.size()) {
        size_t c = 0;
        if (cells.uniform()) {
            c = i / cell_shape(cells.shape)->n_vertices;
        } else {
            c = size_t(std::upper_bound(cells.offsets.begin(), cells.offsets.end(), int32_t(i)) - cells.offsets.begin()) - 1;
        }
        throw InvalidInput("cell " + std::to_string(c) + " uses vertex " + std::to_string(cells.vertices[i]) + ", but there are " +
                           std::to_string(nv) + " vertices");
    }
}

void VolumeMeshObject::set_cells(CellVertices cells) {
    check_cells(cells);
    auto shared = std::make_shared<const CellVertices>(std::move(cells));
    std::lock_guard lock(topology_mutex_);
    cells_ = std::move(shared);
    faces_given_ = false;
    faces_.reset(), edges_.reset(), adjacency_.reset();
    props_.drop_topology_properties();
    for (Entity e : {Entity::Edge, Entity::Face, Entity::Cell}) selection_[size_t(e)].clear();
    cut_.reset();
    cell_colors_.clear(), colored_by_.clear();
}

void VolumeMeshObject::set_faces(std::shared_ptr<const Faces> faces, std::shared_ptr<const Edges> edges) {
    if (!faces) throw InvalidInput("set_faces: no faces");
    std::shared_ptr<const CellVertices> tuples;
    if (const CellShapeInfo* want = required_shape()) {
        CellVertices t;
        t.shape = want->type;
        t.vertices = cell_tuples_from_faces(*faces, want->type);
        tuples = std::make_shared<const CellVertices>(std::move(t));
    }
    if (edges && edges->face_halfedges.size() != faces->face_vertices.size())
        throw InvalidInput("set_faces: the edges' half-edge loops do not match the faces");
    std::lock_guard lock(topology_mutex_);
    cells_ = std::move(tuples);
    faces_given_ = true;
    faces_ = std::move(faces);
    edges_ = std::move(edges);
    adjacency_.reset();
    props_.drop_topology_properties();
    for (Entity e : {Entity::Edge, Entity::Face, Entity::Cell}) selection_[size_t(e)].clear();
    cut_.reset();
    cell_colors_.clear(), colored_by_.clear();
}

std::shared_ptr<const CellVertices> VolumeMeshObject::shared_cell_vertices() const {
    std::lock_guard lock(topology_mutex_);
    return cells_;
}

size_t VolumeMeshObject::n_cells() const {
    std::lock_guard lock(topology_mutex_);
    if (cells_) return cells_->n_cells();
    return faces_ ? faces_->n_cells() : 0;
}

std::shared_ptr<const Faces> VolumeMeshObject::faces() const {
    std::lock_guard lock(topology_mutex_);
    if (!faces_) {
        faces_ = cells_ ? std::make_shared<const Faces>(faces_from_cells(*cells_, n_vertices()))
                             : std::make_shared<const Faces>(faces_from_loops({}, {}, {}, {}, n_vertices()));
    }
    return faces_;
}

bool VolumeMeshObject::faces_built() const {
    std::lock_guard lock(topology_mutex_);
    return faces_ != nullptr;
}

std::shared_ptr<const Edges> VolumeMeshObject::edges() const {
    auto f = faces();
    std::lock_guard lock(topology_mutex_);
    if (!edges_) edges_ = std::make_shared<const Edges>(edges_from_faces(*f, n_vertices()));
    return edges_;
}

std::shared_ptr<const Adjacency> VolumeMeshObject::adjacency() const {
    auto f = faces();
    auto e = edges();
    std::lock_guard lock(topology_mutex_);
    if (!adjacency_) adjacency_ = std::make_shared<const Adjacency>(build_adjacency(*f, *e, n_vertices()));
    return adjacency_;
}

size_t VolumeMeshObject::entity_count(Entity e) const {
    switch (e) {
        case Entity::Vertex: return n_vertices();
        case Entity::Edge: return edges()->n_edges();
        case Entity::HalfEdge: return 2 * edges()->n_edges();
        case Entity::Face: return faces()->n_faces();
        case Entity::HalfFace: return 2 * faces()->n_faces();
        case Entity::Cell: return n_cells();
        case Entity::Mesh: return 1;
        case Entity::SurfaceElement: return surface_.size();
    }
    return 0;
}

void VolumeMeshObject::set_cut_plane(const CutPlane* plane) {
    if (plane) {
        const auto& n = plane->normal;
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(len > 0) || !std::isfinite(len)) throw InvalidInput("a cut plane needs a non-zero, finite normal");
        for (double x : plane->point)
            if (!std::isfinite(x)) throw InvalidInput("a cut plane needs a finite point");
        cut_ = *plane;
    } else {
        cut_.reset();
    }
}

uint8_t* VolumeMeshObject::selection_data(Entity e) {
    auto& mask = selection_[size_t(e)];
    const size_t n = entity_count(e);
    if (mask.size() != n) mask.assign(n, 0);
    return mask.empty() ? nullptr : mask.data();
}

BoundingBox VolumeMeshObject::bounding_box() const {
    BoundingBox b;
    const PointArray& p = *points_;
    for (size_t i = 0; i + 2 < p.size(); i += 3) b.extend(&p[i]);
    return b;
}

void VolumeMeshObject::copy_into(VolumeMeshObject& o) const {
    copy_base_into(o);
    o.points_ = std::make_shared<PointArray>(*points_);
    {
        std::lock_guard lock(topology_mutex_);
        o.cells_ = cells_;
        o.faces_given_ = faces_given_;
        o.faces_ = faces_, o.edges_ = edges_, o.adjacency_ = adjacency_;
    }
    o.props_ = props_.copy();
    o.surface_ = surface_;
    o.groups_ = groups_;
    o.cut_ = cut_;
    o.cell_colors_ = cell_colors_;
    o.colored_by_ = colored_by_;
    o.selection_ = selection_;
}

std::unique_ptr<DataObject> VolumeMeshObject::clone() const {
    auto o = std::make_unique<VolumeMeshObject>();
    copy_into(*o);
    return o;
}
std::unique_ptr<DataObject> TetrahedralMeshObject::clone() const {
    auto o = std::make_unique<TetrahedralMeshObject>();
    copy_into(*o);
    return o;
}
std::unique_ptr<DataObject> HexahedralMeshObject::clone() const {
    auto o = std::make_unique<HexahedralMeshObject>();
    copy_into(*o);
    return o;
}

void VolumeMeshObject::assign_data(const DataObject& src) {
    auto* s = as_volume_mesh(&src);
    if (!s || s->type_name() != type_name())
        throw InvalidInput("cannot assign a " + src.type_name() + "'s data to a " + type_name());
    auto copy = s->clone();
    swap_contents(static_cast<VolumeMeshObject&>(*copy));
}

void VolumeMeshObject::swap_contents(VolumeMeshObject& o) {
    std::scoped_lock lock(topology_mutex_, o.topology_mutex_);
    std::swap(points_, o.points_);
    std::swap(cells_, o.cells_);
    std::swap(faces_given_, o.faces_given_);
    std::swap(faces_, o.faces_), std::swap(edges_, o.edges_), std::swap(adjacency_, o.adjacency_);
    std::swap(props_, o.props_);
    std::swap(surface_, o.surface_);
    std::swap(groups_, o.groups_);
    std::swap(cut_, o.cut_);
    std::swap(cell_colors_, o.cell_colors_);
    std::swap(colored_by_, o.colored_by_);
    std::swap(selection_, o.selection_);
}

void VolumeMeshObject::swap_data(DataObject& other) {
    auto* o = as_volume_mesh(&other);
    if (!o || o->type_name() != type_name())
        throw InvalidInput("cannot swap a " + type_name() + "'s data with a " + other.type_name() + "'s");
    swap_contents(*o);
}

size_t VolumeMeshObject::data_bytes() const {
    size_t n = sizeof(*this) + points_->size() * sizeof(double) + props_.bytes() + surface_.vertices.size() * 4 +
               cell_colors_.size() * 4;
    std::lock_guard lock(topology_mutex_);
    if (cells_) n += cells_->vertices.size() * 4 + cells_->offsets.size() * 4 + cells_->types.size();
    if (faces_given_ && faces_) n += (faces_->face_vertices.size() + faces_->cell_halffaces.size()) * 4;
    return n;
}

namespace {

// The state a cut, a coloring or a selection changes.
struct ViewStatePart : DataPart {
    UpdateType kind = UpdateType::None;
    std::optional<CutPlane> cut;
    std::vector<float> colors;
    std::string colored_by;
    std::array<std::vector<uint8_t>, kEntityCount> selection;
    size_t bytes() const override {
        size_t n = sizeof(*this) + colors.size() * 4;
        for (auto& s : selection) n += s.size();
        return n;
    }
};

constexpr UpdateType kPartKinds = UpdateType::Visibility | UpdateType::Color | UpdateType::Selection;
constexpr UpdateType kNotParts = UpdateType(~uint32_t(kPartKinds));

}  // namespace

std::unique_ptr<DataPart> VolumeMeshObject::save_part(UpdateType update) const {
    if (!any(update) || any(update & kNotParts)) return nullptr;
    auto p = std::make_unique<ViewStatePart>();
    p->kind = update;
    if (touches(update, UpdateType::Visibility)) p->cut = cut_;
    if (touches(update, UpdateType::Color)) p->colors = cell_colors_, p->colored_by = colored_by_;
    if (touches(update, UpdateType::Selection)) p->selection = selection_;
    return p;
}

bool VolumeMeshObject::assign_part(const DataObject& src, UpdateType update) {
    auto* s = as_volume_mesh(&src);
    if (!s || any(update & kNotParts) || s->n_cells() != n_cells() || s->n_vertices() != n_vertices()) return false;
    if (touches(update, UpdateType::Visibility)) cut_ = s->cut_;
    if (touches(update, UpdateType::Color)) cell_colors_ = s->cell_colors_, colored_by_ = s->colored_by_;
    if (touches(update, UpdateType::Selection)) selection_ = s->selection_;
    return true;
}

void VolumeMeshObject::swap_part(DataPart& part) {
    auto* p = dynamic_cast<ViewStatePart*>(&part);
    if (!p) throw InvalidInput("not a volume mesh's saved part");
    if (touches(p->kind, UpdateType::Color) && !p->colors.empty() && p->colors.size() != 4 * n_cells())
        throw InvalidInput("the saved cell colors no longer match the cells");
    if (touches(p->kind, UpdateType::Visibility)) std::swap(cut_, p->cut);
    if (touches(p->kind, UpdateType::Color)) std::swap(cell_colors_, p->colors), std::swap(colored_by_, p->colored_by);
    if (touches(p->kind, UpdateType::Selection)) std::swap(selection_, p->selection);
}

std::unique_ptr<VolumeMeshObject> make_volume_mesh(PointArray points, CellVertices cells, bool prefer_polyhedral) {
    std::unique_ptr<VolumeMeshObject> obj;
    bool all_same = cells.uniform();
    if (!all_same && !cells.types.empty()) {
        all_same = std::all_of(cells.types.begin(), cells.types.end(), [&](uint8_t t) { return t == cells.types[0]; });
        if (all_same) {
            cells.shape = CellType(cells.types[0]);
            cells.types.clear();
            cells.offsets.clear();
        }
    }
    if (!prefer_polyhedral && all_same && cells.shape == CellType::Tetrahedron)
        obj = std::make_unique<TetrahedralMeshObject>();
    else if (!prefer_polyhedral && all_same && cells.shape == CellType::Hexahedron)
        obj = std::make_unique<HexahedralMeshObject>();
    else
        obj = std::make_unique<VolumeMeshObject>();
    obj->points() = std::move(points);
    obj->set_cells(std::move(cells));
    return obj;
}

std::unique_ptr<VolumeMeshObject> make_volume_mesh(PointArray points, std::shared_ptr<const Faces> faces,
                                                   std::shared_ptr<const Edges> edges) {
    const auto all_cells = [&](size_t n_halffaces, size_t face_size) {
        for (size_t c = 0; c < faces->n_cells(); ++c) {
            if (faces->cell(c).size() != n_halffaces) return false;
            for (int32_t h : faces->cell(c))
                if (faces->face_size(size_t(h >> 1)) != face_size) return false;
        }
        return faces->n_cells() > 0;
    };
    std::unique_ptr<VolumeMeshObject> obj;
    if (all_cells(4, 3))
        obj = std::make_unique<TetrahedralMeshObject>();
    else if (all_cells(6, 4))
        obj = std::make_unique<HexahedralMeshObject>();
    obj = obj ? std::move(obj) : std::make_unique<VolumeMeshObject>();
    obj->points() = std::move(points);
    try {
        obj->set_faces(faces, edges);
    } catch (const InvalidInput&) {
        if (!obj->required_shape()) throw;
        // Faces that look like tets or hexes but are not: keep them as polyhedra.
        PointArray kept = std::move(obj->points());
        obj = std::make_unique<VolumeMeshObject>();
        obj->points() = std::move(kept);
        obj->set_faces(std::move(faces), std::move(edges));
    }
    return obj;
}

VolumeMeshObject* as_volume_mesh(DataObject* obj) { return dynamic_cast<VolumeMeshObject*>(obj); }
const VolumeMeshObject* as_volume_mesh(const DataObject* obj) { return dynamic_cast<const VolumeMeshObject*>(obj); }

}  // namespace of
