#include "openflipper/plugins/file_ply/ply_header.h"

#include <cstring>
#include <string_view>

#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/number_parse.h"

namespace of::io {

size_t ply_type_size(PlyType t) {
    static constexpr size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    return sizes[size_t(t)];
}

int PlyElement::find(const std::string& prop) const {
    for (size_t i = 0; i < properties.size(); ++i)
        if (properties[i].name == prop) return int(i);
    return -1;
}

bool PlyElement::fixed_size() const {
    for (auto& p : properties)
        if (p.is_list) return false;
    return true;
}

size_t PlyElement::row_size() const {
    size_t s = 0;
    for (auto& p : properties) s += ply_type_size(p.type);
    return s;
}

const PlyElement* PlyHeader::find(const std::string& element) const {
    for (auto& e : elements)
        if (e.name == element) return &e;
    return nullptr;
}

namespace {

bool parse_type(std::string_view s, PlyType& t) {
    struct Name {
        const char* a;
        const char* b;
        PlyType t;
    };
    static constexpr Name names[] = {{"char", "int8", PlyType::Int8},      {"uchar", "uint8", PlyType::UInt8},
                                     {"short", "int16", PlyType::Int16},   {"ushort", "uint16", PlyType::UInt16},
                                     {"int", "int32", PlyType::Int32},     {"uint", "uint32", PlyType::UInt32},
                                     {"float", "float32", PlyType::Float32}, {"double", "float64", PlyType::Float64}};
    for (auto& n : names)
        if (s == n.a || s == n.b) {
            t = n.t;
            return true;
        }
    return false;
}

// The words a PLY header line may start with.
bool is_keyword(std::string_view w) {
    for (const char* k : {"ply", "format", "comment", "obj_info", "element", "property", "end_header"})
        if (w == k) return true;
    return false;
}

// Splits one header line into blank-separated words.
std::vector<std::string_view> words(const char* p, const char* eol) {
    std::vector<std::string_view> w;
    for (;;) {
        p = skip_blanks(p, eol);
        if (p >= eol) return w;
        const char* s = p;
        while (p < eol && !is_blank(*p)) ++p;
        w.emplace_back(s, size_t(p - s));
    }
}

}  // namespace

PlyHeader parse_ply_header(const std::string& path, const char* data, size_t size) {
    const char* end = data + size;
    if (size < 3 || std::memcmp(data, "ply", 3) != 0 || (size > 3 && !is_space(data[3])))
        fail_at_byte(path, 0, "not a PLY file (does not start with 'ply')");
    PlyHeader h;
    bool have_format = false;
    const char* p = data;
    for (int line = 0;; ++line) {
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
        if (!eol) fail_at_line(path, data, p, "unexpected end of file in the header (no end_header)");
        auto w = words(p, eol);
        auto fail = [&](const std::string& what) { fail_at_line(path, data, p, what); };
        if (line == 0 || w.empty()) {
        } else if (w[0] == "end_header") {
            h.data_offset = size_t(eol + 1 - data);
            break;
        } else if (w[0] == "comment" || w[0] == "obj_info") {
        } else if (w[0] == "format") {
            if (w.size() < 2) fail("format line without a format");
            if (w[1] == "ascii")
                h.format = PlyFormat::Ascii;
            else if (w[1] == "binary_little_endian")
                h.format = PlyFormat::BinaryLittleEndian;
            else if (w[1] == "binary_big_endian")
                h.format = PlyFormat::BinaryBigEndian;
            else
                fail("unknown format '" + std::string(w[1]) + "'");
            have_format = true;
        } else if (w[0] == "element") {
            int64_t count = 0;
            if (w.size() < 3 || !parse_int_token(w[2].data(), w[2].data() + w[2].size(), count) || count < 0)
                fail("element line needs a name and a non-negative count");
            if (h.find(std::string(w[1]))) fail("element '" + std::string(w[1]) + "' declared twice");
            h.elements.push_back({std::string(w[1]), uint64_t(count), {}});
        } else if (w[0] == "property") {
            if (h.elements.empty()) fail("property before any element");
            PlyProperty prop;
            if (w.size() >= 5 && w[1] == "list") {
                prop.is_list = true;
                if (!parse_type(w[2], prop.count_type) || !parse_type(w[3], prop.type))
                    fail("unknown list property types '" + std::string(w[2]) + " " + std::string(w[3]) + "'");
                if (prop.count_type == PlyType::Float32 || prop.count_type == PlyType::Float64)
                    fail("list count type must be an integer type");
                prop.name = std::string(w[4]);
            } else if (w.size() >= 3 && w[1] != "list") {
                if (!parse_type(w[1], prop.type)) fail("unknown property type '" + std::string(w[1]) + "'");
                prop.name = std::string(w[2]);
            } else {
                fail("malformed property line");
            }
            h.elements.back().properties.push_back(std::move(prop));
        } else if (h.elements.empty() && !is_keyword(w[0])) {
            if (h.stray_lines++ == 0) {
                h.first_stray.assign(p, size_t(eol - p));
                h.first_stray = h.first_stray.substr(0, 80);
                h.first_stray_line = size_t(line) + 1;
            }
        } else {
            fail("unexpected header line starting with '" + std::string(w[0]).substr(0, 40) + "'");
        }
        p = eol + 1;
    }
    if (!have_format) fail_at_byte(path, 0, "PLY header has no format line");
    return h;
}

}  // namespace of::io
