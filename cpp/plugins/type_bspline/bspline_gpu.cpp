// The GPU geometry of BSplineCurve and BSplineSurface (their TypeHooks::gpu):
// the drawing of bspline_drawing.h as float buffers, with per-vertex colors
// that show the selection (control points and knot markers in the
// selection color when selected). The buffers are small next to the
// tessellation, so every stale part rebuilds all of them.
#include "bspline_render.h"

#include "bspline_drawing.h"
#include "openflipper/core/errors.h"
#include "openflipper/types/bspline_objects.h"

namespace of {

namespace {

std::vector<float> to_float(const std::vector<double>& v) { return {v.begin(), v.end()}; }

// Whether marker m's knot is selected.
bool marker_selected(const DataObject& obj, const bspline_draw::Marker& m) {
    auto at = [&m](const std::vector<uint8_t>& mask) { return size_t(m.knot) < mask.size() && mask[size_t(m.knot)] != 0; };
    if (auto* c = as_bspline_curve(&obj)) return at(c->selection().knots);
    const SurfaceSelection& s = as_bspline_surface(&obj)->selection();
    return at(m.direction == 0 ? s.knots_u : s.knots_v);
}

const std::vector<uint8_t>& control_mask(const DataObject& obj) {
    if (auto* c = as_bspline_curve(&obj)) return c->selection().control_points;
    return as_bspline_surface(&obj)->selection().control_points;
}

class BSplineGpu final : public GpuGeometryBuilder {
public:
    void update(const DataObject& obj, GpuBuild& b) const override {
        if (!bspline_draw::is_bspline(obj)) throw InvalidInput(obj.type_name() + " geometry: not a B-spline curve or surface");
        bspline_draw::Drawing d = bspline_draw::make(obj);
        const size_t n = d.points.size() / 3;
        const uint32_t selected = pack_rgba8(1.0f, 0.1f, 0.1f, 1.0f), control = pack_rgba8(0.1f, 0.2f, 0.8f, 1.0f),
                       knot = pack_rgba8(0.1f, 0.6f, 0.1f, 1.0f), other = pack_rgba8(1, 1, 1, 1);
        std::vector<uint32_t> colors(n, other);
        const std::vector<uint8_t>& cmask = control_mask(obj);
        for (size_t i = 0; i < d.counts.control; ++i) colors[i] = i < cmask.size() && cmask[i] ? selected : control;
        std::vector<bspline_draw::Marker> ms = bspline_draw::markers(obj);
        for (size_t i = 0; i < ms.size(); ++i) colors[d.counts.control + i] = marker_selected(obj, ms[i]) ? selected : knot;
        for (size_t i = 0; i < d.counts.picked; ++i) colors[d.counts.control + d.counts.markers + i] = selected;

        GpuGeometry& g = b.geometry;
        b.upload(g.positions, to_float(d.points));
        b.upload(g.normals, to_float(d.normals));
        b.upload(g.edges, d.lines);
        b.upload(g.triangles, d.triangles);
        b.upload(g.colors, colors);
        g.n_vertices = uint32_t(n);
        g.n_edge_indices = uint32_t(d.lines.size());
        g.n_triangle_indices = uint32_t(d.triangles.size());
        g.has_vertex_colors = true;
        b.triangle_primitive.assign(d.triangles.size() / 3, 0u);  // one primitive: the surface
    }
};

}  // namespace

std::shared_ptr<const GpuGeometryBuilder> bspline_gpu() { return std::make_shared<BSplineGpu>(); }

}  // namespace of
