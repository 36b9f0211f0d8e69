#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <sstream>

#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_common/mesh_result.h"
#include "openflipper/plugins/file_om/checked_importer.h"
#include "openflipper/plugins/file_om/om_chunks.h"
#include "openflipper/plugins/file_om/om_io.h"
#include "openflipper/types/mesh_traits.h"

namespace of::io {

namespace {

struct Counts {
    uint64_t vertices, faces;
};

// magic "OM", mesh kind T/Q/P, version, then vertex, face, edge counts (uint32 LE).
Counts check_header(const InputFile& f) {
    const char* d = f.data();
    if (f.size() < 16) fail_at_byte(f.path(), f.size(), "too short for an OM file (" + std::to_string(f.size()) + " bytes)");
    if (d[0] != 'O' || d[1] != 'M') fail_at_byte(f.path(), 0, "not an OM file (no 'OM' magic)");
    if (d[2] != 'T' && d[2] != 'Q' && d[2] != 'P') fail_at_byte(f.path(), 2, "unknown OM mesh kind");
    const uint64_t nv = load_value<uint32_t>(d + 4, false), nf = load_value<uint32_t>(d + 8, false),
                   ne = load_value<uint32_t>(d + 12, false);
    // Positions alone take 12 bytes per vertex; every face and edge at least 1.
    if (nv * 12 > f.size() || nf > f.size() || ne > f.size())
        fail_at_byte(f.path(), 4, "header declares " + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces and " +
                                      std::to_string(ne) + " edges, more than a " + std::to_string(f.size()) +
                                      "-byte file can hold");
    return {nv, nf};
}

// Whether the halfedge structure read from the file can be walked: every
// next, to-vertex and face index in range, and each face's cycle of next
// halfedges closed and owned by that face (a damaged file could send
// fv_range around forever).
bool connectivity_ok(const PolyMesh& m) {
    for (auto h : m.halfedges()) {
        const auto f = m.face_handle(h);
        if (!m.is_valid_handle(m.next_halfedge_handle(h)) || !m.is_valid_handle(m.to_vertex_handle(h)) ||
            !(f.idx() == -1 || m.is_valid_handle(f)))
            return false;
    }
    for (auto f : m.faces()) {
        const auto h0 = m.halfedge_handle(f);
        if (!m.is_valid_handle(h0)) return false;
        size_t steps = 0;
        for (auto h = h0;;) {
            if (m.face_handle(h) != f || ++steps > m.n_halfedges()) return false;
            h = m.next_halfedge_handle(h);
            if (h == h0) break;
        }
    }
    return true;
}

}  // namespace

std::unique_ptr<DataObject> read_om(const std::string& path, const FileOptions& opts) {
    Counts declared{};
    std::string chunks;
    {
        InputFile file(path);
        declared = check_header(file);
        chunks = om_chunks_to_read(file);
    }
    PolyMesh mesh;
    mesh.request_vertex_normals();
    mesh.request_vertex_colors();
    mesh.request_face_colors();
    mesh.request_vertex_texcoords2D();
    OpenMesh::IO::Options o = OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::VertexNormal |
                              OpenMesh::IO::Options::VertexColor | OpenMesh::IO::Options::FaceColor |
                              OpenMesh::IO::Options::VertexTexCoord;
    std::istringstream in(std::move(chunks), std::ios::binary);
    const bool err_on = ::omerr().is_enabled(), log_on = ::omlog().is_enabled();
    ::omerr().disable();
    ::omlog().disable();
    CheckedImporter<PolyMesh> importer(mesh);
    bool ok = false;
    std::string thrown;
    try {
        ok = in && OpenMesh::IO::IOManager().read(in, ".om", importer, o);
    } catch (const std::exception& e) {  // bad_alloc, or OpenMesh's own
        thrown = std::string(": ") + e.what();
    }
    if (err_on) ::omerr().enable();
    if (log_on) ::omlog().enable();
    if (!ok) fail_file(path, "OpenMesh's OM reader could not read the file (damaged or truncated)" + thrown);
    if (importer.bad() || !connectivity_ok(mesh))
        fail_file(path, "damaged connectivity: an index is out of range or a face's halfedge cycle is broken");
    // OpenMesh stops quietly at the end of a truncated file: compare with the header.
    if (mesh.n_vertices() != declared.vertices || mesh.n_faces() != declared.faces)
        fail_file(path, "truncated or damaged: the header declares " + std::to_string(declared.vertices) + " vertices and " +
                            std::to_string(declared.faces) + " faces, the data holds " + std::to_string(mesh.n_vertices()) +
                            " and " + std::to_string(mesh.n_faces()));

    MeshArrays a;
    const size_t nv = mesh.n_vertices();
    a.points.resize(3 * nv);
    for (size_t v = 0; v < nv; ++v)
        for (int k = 0; k < 3; ++k) a.points[3 * v + size_t(k)] = mesh.point(OpenMesh::VertexHandle(int(v)))[k];
    if (o.vertex_has_normal()) {
        a.vertex_normals.resize(3 * nv);
        for (size_t v = 0; v < nv; ++v)
            for (int k = 0; k < 3; ++k) a.vertex_normals[3 * v + size_t(k)] = mesh.normal(OpenMesh::VertexHandle(int(v)))[k];
    }
    if (o.vertex_has_color()) {
        a.vertex_colors.resize(4 * nv);
        for (size_t v = 0; v < nv; ++v)
            for (int k = 0; k < 4; ++k) a.vertex_colors[4 * v + size_t(k)] = mesh.color(OpenMesh::VertexHandle(int(v)))[k];
    }
    if (o.vertex_has_texcoord()) {
        a.vertex_texcoords.resize(2 * nv);
        for (size_t v = 0; v < nv; ++v)
            for (int k = 0; k < 2; ++k) a.vertex_texcoords[2 * v + size_t(k)] = mesh.texcoord2D(OpenMesh::VertexHandle(int(v)))[k];
    }
    if (mesh.n_faces()) a.face_offsets.push_back(0);
    for (auto fh : mesh.faces()) {
        for (auto vh : mesh.fv_range(fh)) a.face_indices.push_back(uint32_t(vh.idx()));
        a.face_offsets.push_back(uint32_t(a.face_indices.size()));
        if (o.face_has_color())
            for (int k = 0; k < 4; ++k) a.face_colors.push_back(mesh.color(fh)[k]);
    }
    return make_mesh_object(std::move(a), opts, path, "file_om");
}

}  // namespace of::io
