#pragma once
// Shared checks and lookups of the volume-mesh writers.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "openflipper/types/volume/volume_mesh.h"

namespace of::io {

// obj as a volume mesh; throws InvalidInput naming the format for other types.
const VolumeMeshObject& volume_to_write(const DataObject& obj, const std::string& format);
// The cells as vertex tuples; throws InvalidInput for polyhedral cells
// given by faces (naming the formats that hold them).
const volume::CellVertices& element_cells(const VolumeMeshObject& vm, const std::string& format);
// A scalar property's values as integers (one per entity), or nothing when
// the mesh has no such property or it is not a scalar.
std::optional<std::vector<int64_t>> integer_property(const VolumeMeshObject& vm, volume::Entity e, const std::string& name);
// The file a writer's output becomes: the registry hands writers a temporary
// path beside it (atomic_write.h); warnings name the file the user asked for.
std::string written_path(const std::string& path);
// Double value i of a property (any dtype).
double property_value(const volume::Property& p, size_t i);

}  // namespace of::io
