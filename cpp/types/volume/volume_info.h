#pragma once
// What vm.info() reports about a volume mesh: counts, volume, quality,
// inverted cells, the boundary surface (faces, area, components, whether
// it is closed and manifold) and the cell components. Inverted and
// degenerate cells are reported here, never refused by the readers.
#include <cstddef>
#include <string>
#include <vector>

#include "openflipper/core/value.h"
#include "openflipper/types/volume/volume_mesh.h"

namespace of::volume {

struct VolumeInfo {
    std::string type;
    size_t vertices = 0, edges = 0, faces = 0, cells = 0;
    BoundingBox bbox;
    double volume = 0;                         // sum of the signed cell volumes
    double min_cell_volume = 0, max_cell_volume = 0;
    size_t inverted_cells = 0;                 // negative volume
    size_t degenerate_cells = 0;               // zero volume (relative to the bbox), or a vertex used twice
    std::string quality;                       // the measure of min/mean/max_quality
    double min_quality = 0, mean_quality = 0, max_quality = 0;  // NaN when no cell has the measure
    double min_dihedral_angle = 0;             // tets, degrees; NaN otherwise
    size_t boundary_faces = 0;
    double boundary_area = 0;
    size_t boundary_components = 0;
    bool boundary_closed = true;               // the boundary surface has no open edges
    size_t components = 0;                     // cells connected through faces
    size_t non_manifold_faces = 0;             // shared by more than two cells
    size_t orientation_conflicts = 0;          // faces both of whose cells list them the same way round
    size_t non_manifold_edges = 0;             // of the boundary surface: more than two boundary faces
    size_t non_manifold_vertices = 0;          // of the boundary surface: several fans of boundary faces
    bool manifold = true;
    size_t unreferenced_vertices = 0;
    size_t surface_elements = 0;
};

VolumeInfo compute_volume_info(const VolumeMeshObject& vm);
// The info as typed values (ints stay ints; the bbox as bbox_min_x ... bbox_max_z).
ValueDict volume_info_dict(const VolumeInfo& info);

// Component of each cell (cells sharing a face are connected), numbered
// in order of their first cell.
std::vector<int32_t> cell_components(const VolumeMeshObject& vm);

}  // namespace of::volume
