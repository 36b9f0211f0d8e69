#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_ovm/ovm_io.h"
#include "openflipper/plugins/file_ovm/ovm_properties.h"
#include "openflipper/plugins/file_volume_common/text_rows.h"
#include "openflipper/plugins/file_volume_common/volume_export.h"

namespace of::io {

using namespace volume;

void write_ovm(const DataObject& obj, const std::string& path, const FileOptions&) {
    const VolumeMeshObject& vm = volume_to_write(obj, "OpenVolumeMesh .ovm");
    const auto faces = vm.faces();
    const auto edges = vm.edges();
    OutputFile out(path);
    out.put("OVM ASCII\nVertices\n");
    const size_t nv = vm.n_vertices();
    out.put_int(int64_t(nv)), out.put('\n');
    const double* P = vm.points().data();
    write_rows(out, nv, [&](size_t i, RowText& t) {
        t.real(P[3 * i]), t.put(' '), t.real(P[3 * i + 1]), t.put(' '), t.real(P[3 * i + 2]), t.put('\n');
    });
    out.put("Edges\n"), out.put_int(int64_t(edges->n_edges())), out.put('\n');
    write_rows(out, edges->n_edges(), [&](size_t e, RowText& t) {
        t.integer(edges->edges[2 * e]), t.put(' '), t.integer(edges->edges[2 * e + 1]), t.put('\n');
    });
    out.put("Faces\n"), out.put_int(int64_t(faces->n_faces())), out.put('\n');
    write_rows(out, faces->n_faces(), [&](size_t f, RowText& t) {
        t.integer(int64_t(faces->face_size(f)));
        for (int32_t p = faces->face_offsets[f]; p < faces->face_offsets[f + 1]; ++p) t.put(' '), t.integer(edges->face_halfedges[size_t(p)]);
        t.put('\n');
    });
    out.put("Polyhedra\n"), out.put_int(int64_t(faces->n_cells())), out.put('\n');
    write_rows(out, faces->n_cells(), [&](size_t c, RowText& t) {
        const auto hfs = faces->cell(c);
        t.integer(int64_t(hfs.size()));
        for (int32_t h : hfs) t.put(' '), t.integer(h);
        t.put('\n');
    });
    for (Entity e : {Entity::Vertex, Entity::Edge, Entity::HalfEdge, Entity::Face, Entity::HalfFace, Entity::Cell, Entity::Mesh})
        for (const Property& p : vm.properties().of(e)) {
            out.put(ovm::ascii_prefix(e)), out.put(' '), out.put(ovm::ascii_name(p)), out.put(" \""), out.put(p.name), out.put("\"\n");
            const bool integral = p.dtype != DType::Float32 && p.dtype != DType::Float64;
            write_rows(out, p.count(), [&](size_t i, RowText& t) {
                for (size_t k = 0; k < p.components; ++k) {
                    if (k) t.put(' ');
                    const size_t j = i * p.components + k;
                    if (p.dtype == DType::Int64)
                        t.integer(p.as<int64_t>()[j]);
                    else if (integral)
                        t.integer(int64_t(property_value(p, j)));
                    else if (p.dtype == DType::Float32)
                        t.real(double(p.as<float>()[j]));
                    else
                        t.real(p.as<double>()[j]);
                }
                t.put('\n');
            });
        }
    out.close();
    if (vm.surface_elements().size())
        Logger::instance().warning("file_ovm", written_path(path) + ": " + std::to_string(vm.surface_elements().size()) +
                                                   " surface elements not written (OpenVolumeMesh files have no place for them)");
}

}  // namespace of::io
