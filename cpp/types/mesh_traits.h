#pragma once
// OpenMesh kernels used by the framework: double-precision points and
// normals, RGBA float colors, status bits, 2D texture coordinates.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace of {

struct MeshTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    using Color = OpenMesh::Vec4f;
    using TexCoord2D = OpenMesh::Vec2f;
    VertexAttributes(OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Status);
    EdgeAttributes(OpenMesh::Attributes::Status);
    HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge | OpenMesh::Attributes::Status);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;

}  // namespace of
