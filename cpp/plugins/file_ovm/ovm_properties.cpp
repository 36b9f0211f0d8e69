#include "openflipper/plugins/file_ovm/ovm_properties.h"

#include <algorithm>
#include <cctype>

namespace of::io::ovm {

using volume::Entity;

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

struct Named {
    const char* name;
    PropType type;
};

constexpr Named kAscii[] = {
    {"int", {DType::Int32, 1, 4, true}},      {"uint", {DType::UInt32, 1, 4, false}}, {"short", {DType::Int32, 1, 2, true}},
    {"long", {DType::Int64, 1, 8, true}},     {"ulong", {DType::Int64, 1, 8, false}}, {"bool", {DType::Bool, 1, 0, false}},
    {"float", {DType::Float32, 1, 4, true}},  {"double", {DType::Float64, 1, 8, true}},
};

constexpr Named kBinary[] = {
    {"b", {DType::Bool, 1, 0, false}},      {"u8", {DType::UInt8, 1, 1, false}},   {"u16", {DType::Int32, 1, 2, false}},
    {"u32", {DType::UInt32, 1, 4, false}},  {"u64", {DType::Int64, 1, 8, false}},  {"i8", {DType::Int32, 1, 1, true}},
    {"i16", {DType::Int32, 1, 2, true}},    {"i32", {DType::Int32, 1, 4, true}},   {"i64", {DType::Int64, 1, 8, true}},
    {"f", {DType::Float32, 1, 4, true}},    {"d", {DType::Float64, 1, 8, true}},   {"vh", {DType::Int32, 1, 4, true}},
    {"eh", {DType::Int32, 1, 4, true}},     {"heh", {DType::Int32, 1, 4, true}},   {"fh", {DType::Int32, 1, 4, true}},
    {"hfh", {DType::Int32, 1, 4, true}},    {"ch", {DType::Int32, 1, 4, true}},
};

// The component count of a vector type "vec3d" (ASCII) / "3d" (binary).
bool vector_type(const std::string& rest, uint32_t n, bool ascii, PropType& out) {
    if (n < 2 || n > 4) return false;
    const std::string f = "f", d = "d", i = ascii ? "i" : "i32", ui = ascii ? "ui" : "u32";
    if (rest == f) out = {DType::Float32, n, 4, true};
    else if (rest == d) out = {DType::Float64, n, 8, true};
    else if (rest == i) out = {DType::Int32, n, 4, true};
    else if (rest == ui) out = {DType::UInt32, n, 4, false};
    else return false;
    return true;
}

bool fits(const PropType& t, const volume::Property& p) { return t.dtype == p.dtype && t.components == p.components; }

}  // namespace

bool ascii_type(const std::string& name_in, PropType& out) {
    const std::string name = lower(name_in);
    for (const auto& n : kAscii)
        if (name == n.name) {
            out = n.type;
            return true;
        }
    if (name.size() == 5 || name.size() == 6)
        if (name.rfind("vec", 0) == 0 && std::isdigit(static_cast<unsigned char>(name[3])))
            return vector_type(name.substr(4), uint32_t(name[3] - '0'), true, out);
    return false;
}

bool binary_type(const std::string& name, PropType& out) {
    for (const auto& n : kBinary)
        if (name == n.name) {
            out = n.type;
            return true;
        }
    if (name.size() >= 2 && std::isdigit(static_cast<unsigned char>(name[0])))
        return vector_type(name.substr(1), uint32_t(name[0] - '0'), false, out);
    return false;
}

std::string ascii_name(const volume::Property& p) {
    PropType t;
    if (!p.file_type.empty() && ascii_type(p.file_type, t) && fits(t, p)) return p.file_type;
    if (p.components >= 2 && p.components <= 4) {
        const std::string n = std::to_string(p.components);
        switch (p.dtype) {
            case DType::Float32: return "vec" + n + "f";
            case DType::Int32: return "vec" + n + "i";
            case DType::UInt32: return "vec" + n + "ui";
            default: return "vec" + n + "d";
        }
    }
    switch (p.dtype) {
        case DType::Bool: return "bool";
        case DType::UInt8:
        case DType::Int32: return "int";
        case DType::UInt32: return "uint";
        case DType::Int64: return "long";
        case DType::Float32: return "float";
        case DType::Float64: return "double";
    }
    return "double";
}

std::string binary_name(const volume::Property& p) {
    PropType t;
    if (!p.file_type.empty() && binary_type(p.file_type, t) && fits(t, p)) return p.file_type;
    if (p.components >= 2 && p.components <= 4) {
        const std::string n = std::to_string(p.components);
        switch (p.dtype) {
            case DType::Float32: return n + "f";
            case DType::Int32: return n + "i32";
            case DType::UInt32: return n + "u32";
            default: return n + "d";
        }
    }
    switch (p.dtype) {
        case DType::Bool: return "b";
        case DType::UInt8: return "u8";
        case DType::Int32: return "i32";
        case DType::UInt32: return "u32";
        case DType::Int64: return "i64";
        case DType::Float32: return "f";
        case DType::Float64: return "d";
    }
    return "d";
}

namespace {
constexpr std::pair<const char*, Entity> kPrefixes[] = {{"vprop", Entity::Vertex},  {"eprop", Entity::Edge},
                                                        {"heprop", Entity::HalfEdge}, {"fprop", Entity::Face},
                                                        {"hfprop", Entity::HalfFace}, {"cprop", Entity::Cell},
                                                        {"mprop", Entity::Mesh}};
}

bool ascii_entity(const std::string& prefix, Entity& out) {
    const std::string p = lower(prefix);
    for (auto [name, e] : kPrefixes)
        if (p == name) {
            out = e;
            return true;
        }
    return false;
}

const char* ascii_prefix(Entity e) {
    switch (e) {
        case Entity::Vertex: return "VProp";
        case Entity::Edge: return "EProp";
        case Entity::HalfEdge: return "HEProp";
        case Entity::Face: return "FProp";
        case Entity::HalfFace: return "HFProp";
        case Entity::Cell: return "CProp";
        case Entity::Mesh: return "MProp";
        case Entity::SurfaceElement: return nullptr;
    }
    return nullptr;
}

bool binary_entity(uint8_t code, Entity& out) {
    constexpr Entity kByCode[] = {Entity::Vertex, Entity::Edge, Entity::Face, Entity::Cell,
                                  Entity::HalfEdge, Entity::HalfFace, Entity::Mesh};
    if (code > 6) return false;
    out = kByCode[code];
    return true;
}

uint8_t binary_entity_code(Entity e) {
    switch (e) {
        case Entity::Vertex: return 0;
        case Entity::Edge: return 1;
        case Entity::Face: return 2;
        case Entity::Cell: return 3;
        case Entity::HalfEdge: return 4;
        case Entity::HalfFace: return 5;
        case Entity::Mesh: return 6;
        case Entity::SurfaceElement: return 255;
    }
    return 255;
}

}  // namespace of::io::ovm
