#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cerrno>
#include <fstream>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_system_error.h"
#include "openflipper/plugins/file_om/om_io.h"
#include "openflipper/types/mesh_object.h"

namespace of::io {

namespace {

template <class Obj>
void write(const Obj& obj, const std::string& path) {
    const auto& mesh = obj.mesh();
    OpenMesh::IO::Options o = OpenMesh::IO::Options::Binary;
    if (mesh.has_vertex_colors()) o += OpenMesh::IO::Options::VertexColor;
    if (mesh.has_face_colors()) o += OpenMesh::IO::Options::FaceColor;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw FileSystemError(path, errno ? errno : EIO, "cannot create the file");
    // The file is written to a temporary name, so the format is named explicitly.
    const bool log_on = ::omlog().is_enabled();
    ::omlog().disable();  // the writer reports its byte count there
    const bool ok = OpenMesh::IO::write_mesh(mesh, out, ".om", o);
    if (log_on) ::omlog().enable();
    if (!ok) throw FileFormatError(path, "", "OpenMesh's OM writer failed");
    if (!out.flush()) throw FileSystemError(path, errno ? errno : EIO, "cannot write the file");
}

}  // namespace

void write_om(const DataObject& obj, const std::string& path, const FileOptions&) {
    if (auto* t = as_triangle_mesh(&obj)) return write(*t, path);
    if (auto* p = as_poly_mesh(&obj)) return write(*p, path);
    throw InvalidInput("cannot write a " + obj.type_name() + " as OM (meshes only)");
}

}  // namespace of::io
