#include "openflipper/plugins/file_common/mesh_export.h"

#include "openflipper/core/errors.h"
#include "openflipper/types/mesh_build.h"

namespace of::io {

MeshArrays export_mesh_arrays(const DataObject& obj, bool keep_normals) {
    MeshArrays a;
    if (auto* t = as_triangle_mesh(&obj))
        a = to_arrays(*t);
    else if (auto* p = as_poly_mesh(&obj))
        a = to_arrays(*p);
    else
        throw InvalidInput("cannot write a " + obj.type_name() + " as a mesh file");
    if (!keep_normals) {
        a.vertex_normals.clear();
        a.vertex_normals.shrink_to_fit();
    }
    return a;
}

}  // namespace of::io
