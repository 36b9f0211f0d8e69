#pragma once
// OpenVolumeMesh property types and entity names, as .ovm and .ovmb spell
// them, mapped to our property dtypes and component counts.
#include <cstdint>
#include <string>

#include "openflipper/core/array.h"
#include "openflipper/types/volume/volume_properties.h"

namespace of::io::ovm {

struct PropType {
    DType dtype = DType::Float64;
    uint32_t components = 1;
    size_t file_bytes = 8;  // per component in .ovmb (0: bits)
    bool is_signed = true;
};

// .ovm ASCII type names: "int", "uint", "short", "long", "ulong", "bool",
// "float", "double", "vec3d", "vec2i", ... false for unknown names.
bool ascii_type(const std::string& name, PropType& out);
// .ovmb type names: "b", "u8".."u64", "i8".."i64", "f", "d", handles, "3d", "2f", "4u32", ...
bool binary_type(const std::string& name, PropType& out);
// The name a property is written with: its file_type when that still
// fits its dtype and components, else one derived from them.
std::string ascii_name(const volume::Property& p);
std::string binary_name(const volume::Property& p);

// "VProp", "EProp", "HEProp", "FProp", "HFProp", "CProp", "MProp" (any case).
bool ascii_entity(const std::string& prefix, volume::Entity& out);
const char* ascii_prefix(volume::Entity e);
// .ovmb's PropertyEntity numbers: 0 vertex, 1 edge, 2 face, 3 cell, 4 half-edge, 5 half-face, 6 mesh.
bool binary_entity(uint8_t code, volume::Entity& out);
uint8_t binary_entity_code(volume::Entity e);

}  // namespace of::io::ovm
