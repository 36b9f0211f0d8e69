#include "openflipper/plugins/file_hedra/hedra_io.h"

#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_volume_common/number_block.h"
#include "openflipper/plugins/file_volume_common/text_rows.h"
#include "openflipper/plugins/file_volume_common/volume_export.h"
#include "openflipper/plugins/file_volume_common/volume_result.h"
#include "openflipper/types/volume/cell_orientation.h"

namespace of::io {

using namespace volume;

std::unique_ptr<DataObject> read_hedra(const std::string& path, const FileOptions&) {
    const InputFile file(path);
    TextCursor cur{path, file.data(), file.data(), file.end()};
    const int64_t nv = cur.integer("the vertex count (header: nv nf np)");
    const int64_t nf = cur.integer("the face count (header: nv nf np)");
    const int64_t np = cur.integer("the cell count (header: nv nf np)");
    if (nv < 0 || nf < 0 || np < 0) cur.fail("negative counts in the header");
    cur.next_line();
    // Vertices: the first 3 nv numbers (reals); faces and cells: integers after them.
    const char* vb = cur.p;
    const char* ve = token_position(vb, file.end(), 3 * size_t(nv));
    const auto xyz = parse_reals(path, file.data(), vb, ve);
    if (xyz.size() != 3 * size_t(nv)) fail_at_line(path, file.data(), ve, "the file ends inside its " + std::to_string(nv) + " vertices");
    const auto ints = parse_integers(path, file.data(), ve, file.end());
    const auto at = [&](size_t i) { return token_position(ve, file.end(), i); };
    size_t i = 0;
    IndexArray face_offsets{0}, face_vertices, cell_offsets{0}, cell_halffaces;
    const auto list = [&](int64_t n, const char* what, auto&& item) {
        for (int64_t k = 0; k < n; ++k) {
            if (i >= ints.size()) fail_at_line(path, file.data(), file.end(), std::string("the file ends after ") + std::to_string(k) + " of its " + std::to_string(n) + " " + what);
            const int64_t count = ints[i++];
            if (count < 0 || i + size_t(count) > ints.size())
                fail_at_line(path, file.data(), at(i - 1), std::string(what) + ": entry " + std::to_string(k + 1) + " lists " + std::to_string(count) + " items past the file's end");
            for (int64_t j = 0; j < count; ++j, ++i) item(ints[i], i);
            (what[0] == 'f' ? face_offsets : cell_offsets).push_back(int32_t(what[0] == 'f' ? face_vertices.size() : cell_halffaces.size()));
        }
    };
    list(nf, "faces", [&](int64_t v, size_t pos) {
        if (v < 1 || v > nv) fail_at_line(path, file.data(), at(pos), "a face uses vertex " + std::to_string(v) + ", but there are " + std::to_string(nv) + " (numbered from 1)");
        face_vertices.push_back(int32_t(v - 1));
    });
    list(np, "cells", [&](int64_t f, size_t pos) {
        const int64_t a = f < 0 ? -f : f;
        if (a < 1 || a > nf) fail_at_line(path, file.data(), at(pos), "a cell uses face " + std::to_string(f) + ", but there are " + std::to_string(nf) + " (numbered from 1, signed)");
        cell_halffaces.push_back(int32_t(2 * (a - 1) + (f > 0 ? 1 : 0)));  // positive: the face as listed is seen from outside
    });
    if (i != ints.size()) fail_at_line(path, file.data(), at(i), "more numbers after the " + std::to_string(np) + " cells");
    PointArray points(xyz.begin(), xyz.end());
    try {
        for (size_t f = 0; f + 1 < face_offsets.size(); ++f)
            if (face_offsets[f + 1] - face_offsets[f] < 3)
                fail_file(path, "face " + std::to_string(f + 1) + " has " + std::to_string(face_offsets[f + 1] - face_offsets[f]) +
                                    " vertices (a face needs at least 3)");
        if (const size_t fixed = orient_cells(face_offsets, face_vertices, cell_offsets, cell_halffaces, points.data()))
            log_warnings({std::to_string(fixed) + " of " + std::to_string(np) +
                          " cells list faces whose signs do not make a consistent surface pointing into the cell: re-oriented"},
                         path, "file_hedra");
        auto faces = std::make_shared<const Faces>(faces_from_loops(std::move(face_offsets), std::move(face_vertices),
                                                                    std::move(cell_offsets), std::move(cell_halffaces), size_t(nv)));
        return make_volume_mesh(std::move(points), std::move(faces), nullptr);
    } catch (const InvalidInput& e) {
        fail_file(path, e.what());
    }
}

void write_hedra(const DataObject& obj, const std::string& path, const FileOptions&) {
    const VolumeMeshObject& vm = volume_to_write(obj, "cinolib .hedra");
    const auto faces = vm.faces();
    OutputFile out(path);
    const size_t nv = vm.n_vertices(), nf = faces->n_faces(), nc = faces->n_cells();
    out.put_int(int64_t(nv)), out.put(' '), out.put_int(int64_t(nf)), out.put(' '), out.put_int(int64_t(nc)), out.put('\n');
    const double* P = vm.points().data();
    write_rows(out, nv, [&](size_t v, RowText& t) {
        t.real(P[3 * v]), t.put(' '), t.real(P[3 * v + 1]), t.put(' '), t.real(P[3 * v + 2]), t.put('\n');
    });
    write_rows(out, nf, [&](size_t f, RowText& t) {
        t.integer(int64_t(faces->face_size(f)));
        for (int32_t v : faces->face(f)) t.put(' '), t.integer(int64_t(v) + 1);
        t.put('\n');
    });
    write_rows(out, nc, [&](size_t c, RowText& t) {
        const auto hfs = faces->cell(c);
        t.integer(int64_t(hfs.size()));
        for (int32_t h : hfs) t.put(' '), t.integer((h & 1) ? int64_t(h / 2 + 1) : -int64_t(h / 2 + 1));
        t.put('\n');
    });
    out.close();
}

}  // namespace of::io
