#pragma once
// Repair of cells given by faces whose half-faces do not run consistently
// or point out of the cell (files that list a cell's faces without, or
// with wrong, winding flags): each such cell's faces are turned to agree
// along every shared edge, then as a whole to point into the cell, as
// volume_topology.h has them.
#include <cstddef>

#include "openflipper/types/volume/volume_topology.h"

namespace of::volume {

// Fixes cell_halffaces in place for every cell that does not close with
// consistent orientation (turning it into the cell), then turns consistent
// cells that point out of themselves where that makes two cells claim one
// half-face (cells inverted on their own are kept: info reports them);
// returns how many cells changed. Throws
// InvalidInput naming a cell whose faces do not close even as an
// unoriented surface (an edge used by other than two of its faces).
size_t orient_cells(const IndexArray& face_offsets, const IndexArray& face_vertices, const IndexArray& cell_offsets,
                    IndexArray& cell_halffaces, const double* points);

}  // namespace of::volume
