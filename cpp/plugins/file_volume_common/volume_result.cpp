#include "openflipper/plugins/file_volume_common/volume_result.h"

#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/mesh_result.h"

namespace of::io {

using namespace volume;

size_t VolumeData::n_cells() const {
    size_t n = 0;
    for (auto& b : blocks) n += b.vertices.size() / cell_shape(b.type)->n_vertices;
    return n;
}

CellBlock& VolumeData::block(CellType type) {
    if (blocks.empty() || blocks.back().type != type) blocks.push_back({type, {}});
    return blocks.back();
}

namespace {

CellVertices join_blocks(std::vector<CellBlock>&& blocks) {
    CellVertices cells;
    if (blocks.size() == 1) {
        cells.shape = blocks[0].type;
        cells.vertices = std::move(blocks[0].vertices);
        return cells;
    }
    size_t nc = 0, nv = 0;
    for (auto& b : blocks) nv += b.vertices.size(), nc += b.vertices.size() / cell_shape(b.type)->n_vertices;
    cells.types.reserve(nc);
    cells.offsets.reserve(nc + 1);
    cells.vertices.reserve(nv);
    cells.offsets.push_back(0);
    for (auto& b : blocks) {
        const size_t k = cell_shape(b.type)->n_vertices;
        for (size_t i = 0; i < b.vertices.size(); i += k) {
            cells.types.push_back(uint8_t(b.type));
            cells.offsets.push_back(int32_t(cells.offsets.back() + int32_t(k)));
        }
        cells.vertices.insert(cells.vertices.end(), b.vertices.begin(), b.vertices.end());
    }
    return cells;
}

// Whether quad (a, b, c, d) crosses itself (a bow-tie): in the plane of its
// Newell normal, edge ab meets edge cd or edge bc meets edge da.
bool bow_tie(const double* P, const int32_t* q) {
    double n[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i) {
        const double* a = P + 3 * size_t(q[i]);
        const double* b = P + 3 * size_t(q[(i + 1) % 4]);
        n[0] += (a[1] - b[1]) * (a[2] + b[2]), n[1] += (a[2] - b[2]) * (a[0] + b[0]), n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    // Project along the normal's largest axis.
    const int drop = std::fabs(n[0]) > std::fabs(n[1]) ? (std::fabs(n[0]) > std::fabs(n[2]) ? 0 : 2) : (std::fabs(n[1]) > std::fabs(n[2]) ? 1 : 2);
    const int u = (drop + 1) % 3, v = (drop + 2) % 3;
    double x[4], y[4];
    for (int i = 0; i < 4; ++i) x[i] = P[3 * size_t(q[i]) + size_t(u)], y[i] = P[3 * size_t(q[i]) + size_t(v)];
    const auto orient = [&](int a, int b, int c) { return (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]); };
    const auto cross = [&](int a, int b, int c, int d) {
        return orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
    };
    return cross(0, 1, 2, 3) || cross(1, 2, 3, 0);
}

void check_bow_ties(const VolumeData& d, std::vector<std::string>& warnings) {
    size_t n = 0, first = 0;
    for (size_t e = 0; e < d.surface.size(); ++e)
        if (d.surface.offsets[e + 1] - d.surface.offsets[e] == 4 && bow_tie(d.points.data(), &d.surface.vertices[size_t(d.surface.offsets[e])]))
            if (n++ == 0) first = e;
    if (n)
        warnings.push_back(std::to_string(n) + " quadrilateral elements cross themselves (bow-ties), the first is element " +
                           std::to_string(first + 1) + " of the surface elements");
}

}  // namespace

void log_warnings(const std::vector<std::string>& warnings, const std::string& path, const std::string& plugin) {
    if (warnings.empty()) return;
    std::string msg = path + ": ";
    for (size_t i = 0; i < warnings.size(); ++i) msg += (i ? "; " : "") + warnings[i];
    Logger::instance().warning(plugin, msg);
}

std::unique_ptr<DataObject> make_volume_object(VolumeData&& d, const std::string& path, const std::string& plugin) {
    const size_t nc = d.n_cells();
    if (nc == 0 && d.surface.size() == 0) fail_file(path, "no volume cells and no faces in the file");
    check_bow_ties(d, d.warnings);
    if (nc == 0) {
        d.warnings.push_back("no volume cells: read its " + std::to_string(d.surface.size()) +
                             " surface elements as a surface mesh");
        std::string dropped;
        for (Entity e : {Entity::Vertex, Entity::SurfaceElement, Entity::Mesh})
            for (const Property& p : d.properties.of(e)) dropped += (dropped.empty() ? "" : ", ") + p.name;
        if (!dropped.empty()) d.warnings.push_back("the surface mesh does not keep the properties " + dropped);
        log_warnings(d.warnings, path, plugin);
        MeshArrays a;
        a.points.resize(d.points.size());
        std::copy(d.points.begin(), d.points.end(), a.points.begin());
        a.face_offsets.assign(d.surface.offsets.begin(), d.surface.offsets.end());
        a.face_indices.assign(d.surface.vertices.begin(), d.surface.vertices.end());
        return make_mesh_object(std::move(a), {}, path, plugin);
    }
    std::unique_ptr<VolumeMeshObject> vm;
    try {
        vm = make_volume_mesh(std::move(d.points), join_blocks(std::move(d.blocks)));
    } catch (const InvalidInput& e) {
        fail_file(path, e.what());
    }
    for (Entity e : {Entity::Vertex, Entity::Cell, Entity::SurfaceElement, Entity::Mesh})
        for (const Property& p : d.properties.of(e)) {
            const size_t want = e == Entity::Vertex ? vm->n_vertices()
                                : e == Entity::Cell ? vm->n_cells()
                                : e == Entity::Mesh ? 1
                                                    : d.surface.size();
            if (p.count() != want)
                fail_file(path, "the " + std::string(entity_plural(e)) + " property '" + p.name + "' has " +
                                    std::to_string(p.count()) + " values for " + std::to_string(want) + " " + entity_plural(e));
        }
    vm->properties() = std::move(d.properties);
    vm->surface_elements() = std::move(d.surface);
    vm->group_names() = std::move(d.groups);
    log_warnings(d.warnings, path, plugin);
    return vm;
}

}  // namespace of::io
