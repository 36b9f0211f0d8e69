#pragma once
// PLY header: format, elements and their properties, as declared before
// end_header. Shared by the ASCII and binary element readers.
#include <cstdint>
#include <string>
#include <vector>

namespace of::io {

enum class PlyType : uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFormat : uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;        // the value type (of the items, for a list)
    bool is_list = false;
    PlyType count_type = PlyType::UInt8;    // lists only
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    std::vector<PlyProperty> properties;

    int find(const std::string& prop) const;  // index or -1
    bool fixed_size() const;                  // no list properties
    size_t row_size() const;                  // bytes per row (fixed_size only)
};

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    size_t data_offset = 0;  // first byte after "end_header\n"
    // Lines before the first element that start with no PLY keyword, read
    // as comments (Blender 2.4x writes "Created by Blender3D 247 ..."): how
    // many, and the first with its line number, for the reader's warning.
    size_t stray_lines = 0;
    std::string first_stray;
    size_t first_stray_line = 0;

    const PlyElement* find(const std::string& element) const;
};

size_t ply_type_size(PlyType t);

// fn(T()) for the C++ type T of a PLY scalar type: one switch for the
// readers' per-type loops and loads.
template <class Fn>
decltype(auto) with_ply_type(PlyType t, Fn&& fn) {
    switch (t) {
        case PlyType::Int8: return fn(int8_t());
        case PlyType::UInt8: return fn(uint8_t());
        case PlyType::Int16: return fn(int16_t());
        case PlyType::UInt16: return fn(uint16_t());
        case PlyType::Int32: return fn(int32_t());
        case PlyType::UInt32: return fn(uint32_t());
        case PlyType::Float32: return fn(float());
        case PlyType::Float64: break;
    }
    return fn(double());
}

// Parses the header of data[0, size). Throws FileFormatError naming the line.
PlyHeader parse_ply_header(const std::string& path, const char* data, size_t size);

}  // namespace of::io
