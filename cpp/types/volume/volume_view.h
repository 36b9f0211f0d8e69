#pragma once
// View state of a volume mesh that operations set and renderers read:
// which cells a cut plane removes (and which it cuts), and cell colors
// from per-cell values through a color map.
#include <cstdint>
#include <string>
#include <vector>

#include "openflipper/types/volume/volume_mesh.h"

namespace of::volume {

enum class CutSide : uint8_t {
    Kept = 0,     // no vertex in front of the plane
    Cut = 1,      // vertices on both sides: kept, and drawn as the cut
    Removed = 2,  // vertices in front (the side the normal points to) and none behind
};

// The side of each cell (all Kept when the mesh has no cut plane).
std::vector<CutSide> classify_cells(const VolumeMeshObject& vm);

// RGBA (0..1) for each value through a perceptually uniform map (viridis,
// sampled at 9 stops and interpolated), lo -> dark blue, hi -> yellow;
// NaN values get grey. lo == hi maps everything to the middle.
std::vector<float> color_map(const std::vector<double>& values, double lo, double hi);

// Colors the cells by values (one per cell), recording what they show;
// range: [lo, hi], or the values' own min and max when lo > hi.
void color_cells(VolumeMeshObject& vm, const std::vector<double>& values, const std::string& what, double lo = 1,
                 double hi = 0);

}  // namespace of::volume
