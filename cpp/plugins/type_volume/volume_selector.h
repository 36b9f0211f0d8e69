#pragma once
// The volume mesh selector: primitives vertex, edge, face and cell.
// Each element stands for its representative point (a vertex's position,
// an edge's midpoint, a face's or a cell's vertex centroid). Metaphors:
//   toggle         the element the click hits on the drawn surface (the
//                  boundary, opened by a cut): its face, the face's cell,
//                  corner or edge nearest the hit point
//   volume_lasso   representatives inside the polygon (through the mesh)
//   surface_lasso  vertices, edges and faces of the drawn surface whose
//                  representatives are inside and not hidden by it; cells
//                  that own such a face
//   sphere         representatives within the radius of the hit point
//   component      the elements of the hit cell's component (cells sharing faces)
#include <memory>

#include "openflipper/selection/selector.h"

namespace of::volume {

std::shared_ptr<const sel::Selector> volume_selector();

}  // namespace of::volume
