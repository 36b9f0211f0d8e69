#pragma once
// What the .ovm and .ovmb readers parse, and the volume mesh made of it
// (private to plug-in file_ovm).
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/plugins/file_ovm/ovm_properties.h"
#include "openflipper/plugins/file_volume_common/number_block.h"
#include "openflipper/types/volume/volume_mesh.h"

namespace of::io::ovm {

struct Parsed {
    PointArray points;
    volume::IndexArray edges;                         // 2 per edge
    volume::IndexArray face_offsets, face_halfedges;  // faces as half-edge loops
    volume::IndexArray cell_offsets, cell_halffaces;
    struct Prop {
        volume::Entity entity;
        std::string name, file_type;
        PropType type;
        NumberArray<int64_t> integers;  // integer and bool types
        NumberArray<double> reals;      // float types
        const char* at = nullptr;       // .ovm: where its values start (for messages)
    };
    std::vector<Prop> props;
    std::vector<std::string> skipped;  // properties of types that are not read
};

// Checks the topology and the property sizes; throws FileFormatError.
std::unique_ptr<DataObject> build(Parsed&& parsed, const std::string& path, const char* file_begin);

}  // namespace of::io::ovm
