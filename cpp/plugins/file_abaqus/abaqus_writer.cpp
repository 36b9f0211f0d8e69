#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_abaqus/abaqus_io.h"
#include "openflipper/plugins/file_volume_common/text_rows.h"
#include "openflipper/plugins/file_volume_common/volume_export.h"

namespace of::io {

using namespace volume;

namespace {

const char* cell_type_name(CellType t) {
    switch (t) {
        case CellType::Tetrahedron: return "C3D4";
        case CellType::Hexahedron: return "C3D8";
        case CellType::Wedge: return "C3D6";
        case CellType::Pyramid: return "C3D5";
    }
    return "C3D4";
}

}  // namespace

void write_inp(const DataObject& obj, const std::string& path, const FileOptions&) {
    const VolumeMeshObject& vm = volume_to_write(obj, "Abaqus .inp");
    const CellVertices& cells = element_cells(vm, "Abaqus .inp");
    const SurfaceElements& s = vm.surface_elements();
    for (size_t e = 0; e < s.size(); ++e)
        if (const int32_t k = s.offsets[e + 1] - s.offsets[e]; k != 3 && k != 4)
            throw InvalidInput("Abaqus .inp: surface element " + std::to_string(e) + " has " + std::to_string(k) +
                               " corners (triangles and quads only)");
    const auto node_id = integer_property(vm, Entity::Vertex, "abaqus:node_id");
    const auto cell_id = integer_property(vm, Entity::Cell, "abaqus:element_id");
    const auto surface_id = integer_property(vm, Entity::SurfaceElement, "abaqus:element_id");
    const auto cell_set = integer_property(vm, Entity::Cell, "abaqus:elset");
    const auto surface_set = integer_property(vm, Entity::SurfaceElement, "abaqus:elset");
    const size_t nv = vm.n_vertices(), nc = cells.n_cells();
    const auto node = [&](int32_t v) { return node_id ? (*node_id)[size_t(v)] : int64_t(v) + 1; };
    const auto set_name = [&](int64_t id) -> std::string {
        for (const auto& g : vm.group_names())
            if (g.id == id) return g.name;
        return "SET" + std::to_string(id);
    };

    OutputFile out(path);
    out.put("*HEADING\n");
    out.put(vm.name().empty() ? std::string("openflipper volume mesh") : vm.name().substr(0, 200));
    out.put("\n*NODE\n");
    const double* P = vm.points().data();
    write_rows(out, nv, [&](size_t i, RowText& t) {
        t.integer(node(int32_t(i)));
        for (size_t a = 0; a < 3; ++a) t.text(", "), t.real(P[3 * i + a]);
        t.put('\n');
    });
    // Element blocks: runs of one type and set.
    const auto blocks = [&](size_t n, auto&& type_of, auto&& set_of, auto&& id_of, auto&& vertices_of) {
        for (size_t first = 0; first < n;) {
            size_t last = first + 1;
            while (last < n && type_of(last) == type_of(first) && set_of(last) == set_of(first)) ++last;
            out.put("*ELEMENT, TYPE="), out.put(type_of(first));
            if (set_of(first)) out.put(", ELSET="), out.put(set_name(set_of(first)));
            out.put('\n');
            write_rows(out, last - first, [&](size_t r, RowText& t) {
                const size_t e = first + r;
                t.integer(id_of(e));
                for (int32_t v : vertices_of(e)) t.text(", "), t.integer(node(v));
                t.put('\n');
            });
            first = last;
        }
    };
    blocks(
        nc, [&](size_t c) { return std::string(cell_type_name(cells.type(c))); },
        [&](size_t c) { return cell_set ? (*cell_set)[c] : int64_t(0); },
        [&](size_t c) { return cell_id ? (*cell_id)[c] : int64_t(c) + 1; }, [&](size_t c) { return cells.cell(c); });
    blocks(
        s.size(), [&](size_t e) { return std::string(s.offsets[e + 1] - s.offsets[e] == 3 ? "S3" : "S4"); },
        [&](size_t e) { return surface_set ? (*surface_set)[e] : int64_t(0); },
        [&](size_t e) { return surface_id ? (*surface_id)[e] : int64_t(nc + e) + 1; },
        [&](size_t e) {
            return std::span<const int32_t>(s.vertices.data() + s.offsets[e], size_t(s.offsets[e + 1] - s.offsets[e]));
        });
    out.close();
}

}  // namespace of::io
