#pragma once
// VolumeMeshObject: a cell complex in space (OpenVolumeMesh's model,
// index-based): vertex positions, cells, and the faces, edges and
// incidences between them. Three registered types:
//   VolumeMesh       polyhedral: any cells bounded by polygonal faces
//   TetrahedralMesh  every cell a tetrahedron (4 vertices)  } checked when
//   HexahedralMesh   every cell a hexahedron (8 vertices)   } cells are set
//
// Cells come in one of two forms. Cells given by their vertex tuples
// (every element format, and a polyhedral mesh of mixed tets, hexes,
// wedges and pyramids) keep the tuples; their faces and edges are built
// on first use, once, in parallel, like a surface mesh's halfedges.
// Cells given by faces (OpenVolumeMesh, .hedra) keep the file's faces and
// edges as they are, numbering included; a tet or hex mesh of that form
// also gets its vertex tuples, rebuilt from the faces when it is made.
// The built topology is immutable and shared with copies (undo), so a
// copy costs the points, the tuples and the properties.
//
// Besides cells a file may list surface elements (Medit's boundary
// triangles, Gmsh's 2-D elements with their physical tags): kept with
// their properties so the file round-trips, not part of the complex.
#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/types/volume/volume_adjacency.h"
#include "openflipper/types/volume/volume_properties.h"
#include "openflipper/types/volume/volume_topology.h"

namespace of {

using PointArray = std::vector<double, memory::UninitializedAllocator<double>>;

// A named group of cells or surface elements (Gmsh physical names, Abaqus element sets).
struct VolumeGroupName {
    int dim = 3;  // 3: cells, 2: surface elements, ...
    int id = 0;   // the value of the group's tag property
    std::string name;
    bool operator==(const VolumeGroupName&) const = default;
};

// Face-like elements a file lists besides its cells (kept, not meshed).
struct SurfaceElements {
    volume::IndexArray offsets{0};  // k + 1
    volume::IndexArray vertices;
    size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    bool operator==(const SurfaceElements& o) const { return offsets == o.offsets && vertices == o.vertices; }
};

// A cut plane: cells entirely on the side the normal points to are hidden.
struct CutPlane {
    std::array<double, 3> point{0, 0, 0};
    std::array<double, 3> normal{1, 0, 0};
    bool operator==(const CutPlane&) const = default;
};

class VolumeMeshObject : public DataObject {
public:
    static constexpr const char* kTypeName = "VolumeMesh";
    VolumeMeshObject();
    ~VolumeMeshObject() override;

    // -- geometry ------------------------------------------------------------
    PointArray& points() { return *points_; }  // 3 per vertex; announce Geometry after writing
    const PointArray& points() const { return *points_; }
    // The points' storage, for numpy views: a view keeps the array it was made of alive.
    std::shared_ptr<PointArray> shared_points() const { return points_; }
    size_t n_vertices() const { return points_->size() / 3; }

    // -- cells -----------------------------------------------------------------
    // Cells by vertices (checked: indices < n_vertices, and the type's shape);
    // drops the topology and the edge/face properties. Throws InvalidInput.
    void set_cells(volume::CellVertices cells);
    // Cells by faces (a file's own numbering); edges may be null (built on
    // use). A tet or hex mesh rebuilds its vertex tuples (InvalidInput if a
    // cell is not one).
    void set_faces(std::shared_ptr<const volume::Faces> faces, std::shared_ptr<const volume::Edges> edges = nullptr);
    // The vertex tuples, or nullptr for polyhedral cells given by faces.
    const volume::CellVertices* cell_vertices() const { return cells_.get(); }
    std::shared_ptr<const volume::CellVertices> shared_cell_vertices() const;
    size_t n_cells() const;  // without building anything

    // -- topology, built on first use (any thread; once) ---------------------------
    std::shared_ptr<const volume::Faces> faces() const;
    std::shared_ptr<const volume::Edges> edges() const;
    std::shared_ptr<const volume::Adjacency> adjacency() const;
    bool faces_built() const;
    // True when the faces came from a file (kept as given), false when built from cells.
    bool faces_given() const { return faces_given_; }

    // -- attached data -----------------------------------------------------------------
    volume::PropertyStore& properties() { return props_; }
    const volume::PropertyStore& properties() const { return props_; }
    // How many entities a property of e covers (builds the topology for edges and faces).
    size_t entity_count(volume::Entity e) const;
    SurfaceElements& surface_elements() { return surface_; }
    const SurfaceElements& surface_elements() const { return surface_; }
    std::vector<VolumeGroupName>& group_names() { return groups_; }
    const std::vector<VolumeGroupName>& group_names() const { return groups_; }

    // Cut plane (the view state a cut operation sets; nullptr: none).
    const CutPlane* cut_plane() const { return cut_ ? &*cut_ : nullptr; }
    void set_cut_plane(const CutPlane* plane);
    // RGBA per cell (0..1), empty when cells are not colored, and what they show.
    std::vector<float>& cell_colors() { return cell_colors_; }
    const std::vector<float>& cell_colors() const { return cell_colors_; }
    std::string& colored_by() { return colored_by_; }
    const std::string& colored_by() const { return colored_by_; }

    // Selection masks, one byte per element (0 or 1), sized on first use.
    uint8_t* selection_data(volume::Entity e);  // Vertex, Edge, Face or Cell
    // The mask as it is now (empty until first used; sizes nothing).
    const std::vector<uint8_t>& selection_mask(volume::Entity e) const { return selection_[size_t(e)]; }

    // -- DataObject ----------------------------------------------------------------
    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;
    void swap_data(DataObject& other) override;
    size_t data_bytes() const override;
    // Parts: a cut (Visibility), cell colors (Color) or a selection keep only that state.
    std::unique_ptr<DataPart> save_part(UpdateType update) const override;
    bool assign_part(const DataObject& src, UpdateType update) override;
    void swap_part(DataPart& part) override;

    // The cell shape every cell must have (Tetrahedron, Hexahedron), or none (polyhedral).
    virtual const volume::CellShapeInfo* required_shape() const { return nullptr; }

protected:
    explicit VolumeMeshObject(std::string type_name);
    // Makes obj's data a copy of this one's.
    void copy_into(VolumeMeshObject& obj) const;
    void check_cells(const volume::CellVertices& cells) const;

private:
    void swap_contents(VolumeMeshObject& o);

    std::shared_ptr<PointArray> points_ = std::make_shared<PointArray>();
    std::shared_ptr<const volume::CellVertices> cells_;  // immutable, replaced by set_cells / set_faces
    bool faces_given_ = false;
    mutable std::mutex topology_mutex_;
    mutable std::shared_ptr<const volume::Faces> faces_;
    mutable std::shared_ptr<const volume::Edges> edges_;
    mutable std::shared_ptr<const volume::Adjacency> adjacency_;
    volume::PropertyStore props_;
    SurfaceElements surface_;
    std::vector<VolumeGroupName> groups_;
    std::optional<CutPlane> cut_;
    std::vector<float> cell_colors_;
    std::string colored_by_;
    std::array<std::vector<uint8_t>, volume::kEntityCount> selection_;
};

class TetrahedralMeshObject final : public VolumeMeshObject {
public:
    // cppcheck-suppress duplInheritedMember ; each type names itself, as the registry knows it
    static constexpr const char* kTypeName = "TetrahedralMesh";
    TetrahedralMeshObject() : VolumeMeshObject(kTypeName) {}
    const volume::CellShapeInfo* required_shape() const override { return &volume::tetrahedron(); }
    std::unique_ptr<DataObject> clone() const override;
};

class HexahedralMeshObject final : public VolumeMeshObject {
public:
    // cppcheck-suppress duplInheritedMember ; each type names itself, as the registry knows it
    static constexpr const char* kTypeName = "HexahedralMesh";
    HexahedralMeshObject() : VolumeMeshObject(kTypeName) {}
    const volume::CellShapeInfo* required_shape() const override { return &volume::hexahedron(); }
    std::unique_ptr<DataObject> clone() const override;
};

// A TetrahedralMesh, HexahedralMesh or VolumeMesh, whichever fits the cells
// (prefer_polyhedral keeps a VolumeMesh even when every cell is a tet or hex).
std::unique_ptr<VolumeMeshObject> make_volume_mesh(PointArray points, volume::CellVertices cells,
                                                   bool prefer_polyhedral = false);
// Likewise for cells given by faces: a tet or hex mesh when every cell is
// a closed tet or hex, else a VolumeMesh.
std::unique_ptr<VolumeMeshObject> make_volume_mesh(PointArray points, std::shared_ptr<const volume::Faces> faces,
                                                   std::shared_ptr<const volume::Edges> edges);

// The volume mesh inside obj (any of the three types), else nullptr.
VolumeMeshObject* as_volume_mesh(DataObject* obj);
const VolumeMeshObject* as_volume_mesh(const DataObject* obj);

}  // namespace of
