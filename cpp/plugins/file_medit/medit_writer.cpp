#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/plugins/file_medit/medit_io.h"
#include "openflipper/plugins/file_volume_common/text_rows.h"
#include "openflipper/plugins/file_volume_common/volume_export.h"

namespace of::io {

using namespace volume;

namespace {

struct CellSection {
    const char* name;
    CellType type;
};
constexpr CellSection kCellSections[] = {{"Tetrahedra", CellType::Tetrahedron},
                                        {"Hexahedra", CellType::Hexahedron},
                                        {"Prisms", CellType::Wedge},
                                        {"Pyramids", CellType::Pyramid}};

}  // namespace

void write_medit(const DataObject& obj, const std::string& path, const FileOptions&) {
    const VolumeMeshObject& vm = volume_to_write(obj, "Medit .mesh");
    const CellVertices& cells = element_cells(vm, "Medit .mesh");
    const auto vref = integer_property(vm, Entity::Vertex, "medit:ref");
    const auto cref = integer_property(vm, Entity::Cell, "medit:ref");
    const auto sref = integer_property(vm, Entity::SurfaceElement, "medit:ref");
    const auto ref = [](const std::optional<std::vector<int64_t>>& r, size_t i) { return r ? (*r)[i] : int64_t(0); };

    const SurfaceElements& s = vm.surface_elements();
    size_t skipped_surface = 0;
    for (size_t e = 0; e < s.size(); ++e) skipped_surface += size_t(s.offsets[e + 1] - s.offsets[e]) > 4;
    if (skipped_surface)
        throw InvalidInput("Medit .mesh holds triangles and quadrilaterals; " + std::to_string(skipped_surface) +
                           " surface elements are larger polygons");

    OutputFile out(path);
    out.put("MeshVersionFormatted 2\nDimension 3\n\nVertices\n");
    const size_t nv = vm.n_vertices();
    out.put_int(int64_t(nv));
    out.put('\n');
    const double* P = vm.points().data();
    write_rows(out, nv, [&](size_t i, RowText& t) {
        t.real(P[3 * i]), t.put(' '), t.real(P[3 * i + 1]), t.put(' '), t.real(P[3 * i + 2]), t.put(' ');
        t.integer(ref(vref, i)), t.put('\n');
    });

    for (size_t corners : {size_t(3), size_t(4)}) {
        std::vector<size_t> rows;
        for (size_t e = 0; e < s.size(); ++e)
            if (size_t(s.offsets[e + 1] - s.offsets[e]) == corners) rows.push_back(e);
        if (rows.empty()) continue;
        out.put(corners == 3 ? "\nTriangles\n" : "\nQuadrilaterals\n");
        out.put_int(int64_t(rows.size()));
        out.put('\n');
        write_rows(out, rows.size(), [&](size_t r, RowText& t) {
            const size_t e = rows[r];
            for (int32_t k = s.offsets[e]; k < s.offsets[e + 1]; ++k) t.integer(int64_t(s.vertices[size_t(k)]) + 1), t.put(' ');
            t.integer(ref(sref, e)), t.put('\n');
        });
    }

    const size_t nc = cells.n_cells();
    for (const CellSection& sec : kCellSections) {
        std::vector<size_t> rows;
        if (cells.uniform()) {
            if (cells.shape != sec.type) continue;
        } else {
            for (size_t c = 0; c < nc; ++c)
                if (cells.type(c) == sec.type) rows.push_back(c);
            if (rows.empty()) continue;
        }
        const size_t n = cells.uniform() ? nc : rows.size();
        out.put("\n");
        out.put(sec.name);
        out.put('\n');
        out.put_int(int64_t(n));
        out.put('\n');
        write_rows(out, n, [&](size_t r, RowText& t) {
            const size_t c = cells.uniform() ? r : rows[r];
            for (int32_t v : cells.cell(c)) t.integer(int64_t(v) + 1), t.put(' ');
            t.integer(ref(cref, c)), t.put('\n');
        });
    }
    out.put("\nEnd\n");
    out.close();
}

}  // namespace of::io
