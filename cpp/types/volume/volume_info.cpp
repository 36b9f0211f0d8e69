#include "openflipper/types/volume/volume_info.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "openflipper/types/mesh_info.h"
#include "openflipper/types/union_find.h"
#include "openflipper/types/volume/cell_geometry.h"
#include "openflipper/types/volume/volume_boundary.h"

namespace of::volume {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Range {
    double min = kNaN, max = kNaN, sum = 0;
    size_t n = 0;
    void add(double x) {
        if (std::isnan(x)) return;
        min = n ? std::min(min, x) : x;
        max = n ? std::max(max, x) : x;
        sum += x, ++n;
    }
    double mean() const { return n ? sum / double(n) : kNaN; }
};

bool repeats_a_vertex(std::span<const int32_t> v) {
    for (size_t i = 0; i < v.size(); ++i)
        for (size_t j = i + 1; j < v.size(); ++j)
            if (v[i] == v[j]) return true;
    return false;
}

}  // namespace

std::vector<int32_t> cell_components(const VolumeMeshObject& vm) {
    const auto faces = vm.faces();
    const size_t nc = vm.n_cells();
    UnionFind uf(nc);
    for (size_t f = 0; f < faces->n_faces(); ++f) {
        const int32_t a = faces->halfface_cell[2 * f], b = faces->halfface_cell[2 * f + 1];
        if (a != kNone && b != kNone) uf.unite(uint32_t(a), uint32_t(b));
    }
    std::vector<int32_t> comp(nc), number(nc, -1);
    int32_t next = 0;
    for (size_t c = 0; c < nc; ++c) {
        const uint32_t r = uf.find(uint32_t(c));
        if (number[r] < 0) number[r] = next++;
        comp[c] = number[r];
    }
    return comp;
}

VolumeInfo compute_volume_info(const VolumeMeshObject& vm) {
    VolumeInfo info;
    info.type = vm.type_name();
    info.vertices = vm.n_vertices();
    info.cells = vm.n_cells();
    info.bbox = vm.bounding_box();
    const auto faces = vm.faces();
    info.faces = faces->n_faces();
    info.edges = vm.edges()->n_edges();
    info.non_manifold_faces = faces->non_manifold_faces;
    info.orientation_conflicts = faces->orientation_conflicts;
    info.surface_elements = vm.surface_elements().size();

    const std::vector<double> volumes = cell_volumes(vm);
    double diag = 0;
    if (info.bbox.valid)
        for (int a = 0; a < 3; ++a) diag = std::max(diag, info.bbox.max[size_t(a)] - info.bbox.min[size_t(a)]);
    const double tiny = 1e-12 * diag * diag * diag;
    Range vol;
    const CellVertices* cv = vm.cell_vertices();
    for (size_t c = 0; c < volumes.size(); ++c) {
        const double v = volumes[c];
        vol.add(v);
        if (v < -tiny) ++info.inverted_cells;
        if (std::fabs(v) <= tiny || (cv && repeats_a_vertex(cv->cell(c)))) ++info.degenerate_cells;
    }
    info.volume = vol.sum;
    info.min_cell_volume = vol.n ? vol.min : 0;
    info.max_cell_volume = vol.n ? vol.max : 0;

    const Quality q = default_quality(vm);
    info.quality = quality_name(q);
    Range quality;
    for (double x : q == Quality::Volume ? volumes : cell_quality(vm, q)) quality.add(x);
    info.min_quality = quality.min, info.mean_quality = quality.mean(), info.max_quality = quality.max;
    Range dihedral;
    if (cv && vm.required_shape() == &tetrahedron())
        for (double x : cell_quality(vm, Quality::MinDihedral)) dihedral.add(x);
    info.min_dihedral_angle = dihedral.min;

    const BoundarySurface surface = extract_boundary(vm);
    const MeshInfo s = compute_mesh_info(surface.arrays);
    info.boundary_faces = s.faces;
    info.boundary_area = s.area;
    info.boundary_components = s.components;
    info.boundary_closed = s.boundary_loops == 0;
    info.non_manifold_edges = s.non_manifold_edges;
    info.non_manifold_vertices = s.non_manifold_vertices;
    info.manifold = info.non_manifold_faces == 0 && info.non_manifold_edges == 0 && info.non_manifold_vertices == 0;

    std::vector<int32_t> comp = info.cells ? cell_components(vm) : std::vector<int32_t>{};
    info.components = comp.empty() ? 0 : size_t(*std::max_element(comp.begin(), comp.end())) + 1;

    std::vector<uint8_t> referenced(info.vertices, 0);
    for (int32_t v : faces->face_vertices) referenced[size_t(v)] = 1;
    info.unreferenced_vertices = size_t(std::count(referenced.begin(), referenced.end(), uint8_t(0)));
    return info;
}

ValueDict volume_info_dict(const VolumeInfo& i) {
    const auto real = [](double x) { return std::isnan(x) ? Scalar{} : Scalar{x}; };
    const auto count = [](size_t n) { return Scalar{int64_t(n)}; };
    ValueDict d;
    d["type"] = i.type;
    d["vertices"] = count(i.vertices);
    d["edges"] = count(i.edges);
    d["faces"] = count(i.faces);
    d["cells"] = count(i.cells);
    const char* axis = "xyz";
    for (int a = 0; a < 3; ++a) {
        d[std::string("bbox_min_") + axis[a]] = i.bbox.min[size_t(a)];
        d[std::string("bbox_max_") + axis[a]] = i.bbox.max[size_t(a)];
    }
    d["volume"] = i.volume;
    d["min_cell_volume"] = i.min_cell_volume;
    d["max_cell_volume"] = i.max_cell_volume;
    d["inverted_cells"] = count(i.inverted_cells);
    d["degenerate_cells"] = count(i.degenerate_cells);
    d["quality"] = i.quality;
    d["min_quality"] = real(i.min_quality);
    d["mean_quality"] = real(i.mean_quality);
    d["max_quality"] = real(i.max_quality);
    d["min_dihedral_angle"] = real(i.min_dihedral_angle);
    d["boundary_faces"] = count(i.boundary_faces);
    d["boundary_area"] = i.boundary_area;
    d["boundary_components"] = count(i.boundary_components);
    d["boundary_closed"] = i.boundary_closed;
    d["components"] = count(i.components);
    d["manifold"] = i.manifold;
    d["non_manifold_faces"] = count(i.non_manifold_faces);
    d["orientation_conflicts"] = count(i.orientation_conflicts);
    d["non_manifold_edges"] = count(i.non_manifold_edges);
    d["non_manifold_vertices"] = count(i.non_manifold_vertices);
    d["unreferenced_vertices"] = count(i.unreferenced_vertices);
    d["surface_elements"] = count(i.surface_elements);
    return d;
}

}  // namespace of::volume
