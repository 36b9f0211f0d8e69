#pragma once
// A volume mesh's whole data as named arrays (the TypeRegistry's
// encode/decode hooks: what an `add` command carries so a replay rebuilds
// the mesh bit for bit), and the arrays Python may write through views.
//
// Arrays: "points" (n, 3); cells by vertices as "cells" (c, k) for uniform
// meshes or "cell_types" / "cell_offsets" / "cell_vertices"; cells by faces
// as "face_offsets" / "face_vertices" / "cell_offsets" / "cell_halffaces",
// with "edges" / "face_halfedges" when the file gave its edges;
// "surface_offsets" / "surface_vertices"; "property.<entity>.<name>";
// "selection.<entity>"; "cell_colors". Attributes: group names, the cut
// plane, what the colors show, property file types.
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/type_registry.h"
#include "openflipper/types/volume/volume_mesh.h"

namespace of::volume {

EncodedObject encode_volume_mesh(const VolumeMeshObject& vm);
// Throws InvalidInput naming the array that does not fit.
std::unique_ptr<DataObject> decode_volume_mesh(const EncodedObject& e);

// The writable arrays: points, the selection masks, the cell colors and
// the properties ("property.cells.medit:ref"). Assigning a property name
// adds or replaces that property (any dtype, one row per entity).
std::vector<ArraySlot> volume_array_slots(VolumeMeshObject& vm);
std::string property_slot(Entity e, const std::string& name);
void assign_volume_array(VolumeMeshObject& vm, const std::string& name, const NdArray& a);

// A new, empty object of a volume type name ("VolumeMesh", "TetrahedralMesh", "HexahedralMesh").
std::unique_ptr<VolumeMeshObject> create_volume_mesh(const std::string& type);

}  // namespace of::volume
