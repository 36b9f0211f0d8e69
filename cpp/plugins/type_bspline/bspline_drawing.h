#pragma once
// What a B-spline draws, shared by its GPU geometry (bspline_gpu.cpp), its
// scene-graph node (bspline_node.cpp) and its selector: one vertex buffer
// of [control points | knot markers | picked points | tessellation] and
// one line index buffer of [control polygon / net | curve or surface
// lines]. The node finds the parts from the counts (drawing_counts), which
// need no tessellation.
//
// Knot markers: a curve's knot i (inside the domain) at C(u_i); a
// surface's u knot i at S(u_i, v_start) and v knot j at S(u_start, v_j).
// Picked points: the selected parameters' points.
#include <cstdint>
#include <vector>

#include "openflipper/core/data_object.h"

namespace of::bspline_draw {

// Chord tolerance of the tessellation, relative to the bounding-box diagonal.
constexpr double kRelativeTolerance = 5e-4;

struct Marker {
    int direction = 0;  // 0: a curve's knot or a surface's u knot, 1: a surface's v knot
    int64_t knot = 0;   // index in its knot vector
};

struct Counts {
    size_t control = 0, markers = 0, picked = 0;
    size_t net_line_indices = 0;  // index count of the control polygon / net
};

struct Drawing {
    std::vector<double> points;       // 3 per vertex, in the order above
    std::vector<double> normals;      // 3 per vertex (the tessellation's for surfaces, zero elsewhere)
    std::vector<uint32_t> lines;      // pairs of vertex indices: net, then curve / surface lines
    std::vector<uint32_t> triangles;  // surfaces
    Counts counts;
};

bool is_bspline(const DataObject& obj);
Counts counts(const DataObject& obj);
std::vector<Marker> markers(const DataObject& obj);
// The markers' points (3 each), in markers() order.
std::vector<double> marker_points(const DataObject& obj);
double tolerance(const DataObject& obj);  // kRelativeTolerance times the diagonal (positive)
Drawing make(const DataObject& obj);

}  // namespace of::bspline_draw
