#pragma once
// PendingMesh: a mesh read from a file, kept as its (validated) arrays
// until its halfedge structure is first needed. Loading is then only
// parsing; points, faces, counts and the bounding box are answered from
// the arrays, and anything else builds the mesh (MeshObject::mesh()).
#include <optional>
#include <string>

#include "openflipper/types/face_clean.h"
#include "openflipper/types/load_repairs.h"
#include "openflipper/types/mesh_arrays.h"

namespace of {

struct PendingMesh {
    MeshArrays arrays;  // its points' buffer becomes the mesh's when the build keeps the vertices as they are
    bool triangulate = false;
    std::string path, plugin;  // for the build's warnings
    FaceFacts facts;                  // of arrays' faces, found at load
    std::optional<CleanFaces> faces;  // the faces the mesh will have, made on first need (a view when clean)
    LoadRepairs repairs;              // the reader's, then clean_faces' once faces is made
};

}  // namespace of
