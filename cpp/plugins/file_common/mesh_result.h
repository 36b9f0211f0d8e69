#pragma once
// The last step of every mesh reader: arrays -> the object the caller asked
// for (TriangleMesh / PolyMesh through build_mesh, or a PointCloud of the
// vertices when FileOptions::prefer_type is "PointCloud"). A mesh comes
// back pending (validated now, built on first use, see pending_mesh.h);
// the build logs vertex splits and skipped degenerate faces as warnings
// under the plug-in's name.
#include <memory>
#include <optional>
#include <string>

#include "openflipper/core/file_format_registry.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/types/face_clean.h"
#include "openflipper/types/load_repairs.h"
#include "openflipper/types/mesh_arrays.h"
#include "openflipper/types/point_cloud.h"

namespace of::io {

// Throws FileFormatError when the arrays have no vertices or bad indices.
// known: the faces' facts when the reader found them while parsing;
// by_reader: what the reader repaired (faces of fewer than 3 vertices it skipped).
std::unique_ptr<DataObject> make_mesh_object(MeshArrays&& a, const FileOptions& opts, const std::string& path,
                                             const std::string& plugin, const std::optional<FaceFacts>& known = std::nullopt,
                                             const LoadRepairs& by_reader = {});

// A mesh parsed by Reader (made on the file's bytes; parse() gives the
// arrays, face_facts() what it learnt of the faces, short_faces() the
// faces it skipped), made into its object once the bytes are freed.
template <class Reader>
std::unique_ptr<DataObject> read_file_mesh(const std::string& path, const FileOptions& opts, const std::string& plugin) {
    MeshArrays a;
    std::optional<FaceFacts> facts;
    LoadRepairs repairs;
    {
        const InputFile file(path);
        Reader reader(file);
        a = reader.parse();
        facts = reader.face_facts();
        repairs.dropped_faces = reader.short_faces();
    }
    return make_mesh_object(std::move(a), opts, path, plugin, facts, repairs);
}

// The vertices (with normals and colors) of a as a point cloud.
std::unique_ptr<PointCloudObject> point_cloud_from_arrays(MeshArrays&& a);

}  // namespace of::io
