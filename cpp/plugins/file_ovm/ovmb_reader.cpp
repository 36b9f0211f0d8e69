// OpenVolumeMesh 3's binary format: a 48-byte header (magic "OVMB\n\r\n\xff",
// versions, vertex dimension, topology type, four entity counts), then
// chunks of 16-byte headers (type, version, padding, compression, flags,
// length) padded to 8 bytes: DIRP (property directory), VERT, TOPO
// (edges, faces, cells, in spans), PROP, EOF. Little-endian.
#include <cstring>

#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_ovm/ovm_build.h"
#include "openflipper/plugins/file_ovm/ovm_io.h"

namespace of::io {

using namespace volume;

namespace {

constexpr unsigned char kMagic[8] = {'O', 'V', 'M', 'B', '\n', '\r', '\n', 0xff};

uint32_t fourcc(const char* s) {
    return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 | uint32_t(uint8_t(s[3])) << 24;
}

class OvmbReader {
public:
    OvmbReader(const InputFile& file, const std::string& path) : file_(file), path_(path) {}

    ovm::Parsed read() {
        BinaryReader r(file_.data(), file_.data(), file_.end(), path_, false);
        r.need(48, "the header");
        if (std::memcmp(r.pos(), kMagic, 8) != 0) r.fail("not an OpenVolumeMesh binary file (no OVMB magic)");
        r.skip(8);
        r.read<uint8_t>();  // file version
        const uint8_t header_version = r.read<uint8_t>();
        if (header_version != 1) r.fail("OVMB header version " + std::to_string(header_version) + " is not read (1 is)");
        const uint8_t dim = r.read<uint8_t>();
        topo_type_ = r.read<uint8_t>();
        // cppcheck-suppress knownConditionTrueFalse ; dim is the file's byte (cppcheck misreads read<uint8_t>)
        if (dim != 3) r.fail("vertices of dimension " + std::to_string(dim) + " (3 is read)");
        if (topo_type_ > 2) r.fail("unknown topology type " + std::to_string(topo_type_));
        r.skip(4);
        for (auto& n : counts_) n = r.read<uint64_t>();
        if (counts_[0] > uint64_t(INT32_MAX) || counts_[1] > uint64_t(INT32_MAX) / 2 || counts_[2] > uint64_t(INT32_MAX) / 2 ||
            counts_[3] > uint64_t(INT32_MAX))
            r.fail("entity counts beyond 2^31 are not read");
        if (counts_[0] * 24 > file_.size()) r.fail("the header's vertex count needs more bytes than the file has");
        out_.points.resize(3 * size_t(counts_[0]));
        out_.face_offsets.assign(1, 0);
        out_.cell_offsets.assign(1, 0);
        bool eof = false;
        while (!r.at_end()) {
            if (eof) r.fail("data after the EOF chunk");
            eof = chunk(r);
        }
        if (!eof) fail_at_byte(path_, file_.size(), "the file ends without its EOF chunk (truncated?)");
        const char* names[4] = {"vertices", "edges", "faces", "cells"};
        for (int i = 0; i < 4; ++i)
            if (read_[i] != counts_[i])
                fail_at_byte(path_, file_.size(), "the header says " + std::to_string(counts_[i]) + " " + names[i] + ", the chunks hold " +
                                                      std::to_string(read_[i]));
        for (size_t k = 0; k < props_.size(); ++k)
            if (props_[k].readable && props_[k].filled != props_[k].expected())
                fail_file(path_, "property '" + props_[k].prop.name + "' has values for " + std::to_string(props_[k].filled) +
                                     " of its entities");
        for (auto& p : props_)
            if (p.readable) out_.props.push_back(std::move(p.prop));
        return std::move(out_);
    }

private:
    struct DirEntry {
        ovm::Parsed::Prop prop;
        ovm::PropType type;
        bool readable = false;
        uint64_t filled = 0;
        const OvmbReader* reader = nullptr;
        uint64_t expected() const { return reader->entity_count(prop.entity); }
    };

    uint64_t entity_count(Entity e) const {
        switch (e) {
            case Entity::Vertex: return counts_[0];
            case Entity::Edge: return counts_[1];
            case Entity::HalfEdge: return 2 * counts_[1];
            case Entity::Face: return counts_[2];
            case Entity::HalfFace: return 2 * counts_[2];
            case Entity::Cell: return counts_[3];
            default: return 1;
        }
    }

    // One chunk; true for EOF.
    bool chunk(BinaryReader& r) {
        const size_t at = r.offset();
        const uint32_t type = r.read<uint32_t>("a chunk header");
        const uint8_t version = r.read<uint8_t>("a chunk header");
        const uint8_t padding = r.read<uint8_t>("a chunk header");
        const uint8_t compression = r.read<uint8_t>("a chunk header");
        const uint8_t flags = r.read<uint8_t>("a chunk header");
        const uint64_t length = r.read<uint64_t>("a chunk header");
        if (padding > length) r.fail("chunk padding longer than the chunk");
        if (length > r.remaining()) r.fail("a chunk of " + std::to_string(length) + " bytes, but only " + std::to_string(r.remaining()) + " are left (truncated?)");
        const char* begin = r.pos();
        BinaryReader c(file_.data(), begin, begin + (length - padding), path_, false);
        const bool mandatory = flags & 1;
        if (version != 0 || compression != 0) {
            if (mandatory) fail_at_byte(path_, at, "a mandatory chunk of version " + std::to_string(version) + " / compression " + std::to_string(compression) + " (not read)");
        } else if (type == fourcc("EOF ")) {
            r.skip(length);
            return true;
        } else if (type == fourcc("DIRP")) {
            directory(c);
        } else if (type == fourcc("VERT")) {
            vertices(c);
        } else if (type == fourcc("TOPO")) {
            topology(c);
        } else if (type == fourcc("PROP")) {
            property(c);
        } else if (mandatory) {
            fail_at_byte(path_, at, "unknown mandatory chunk type");
        }
        if (!c.at_end() && (type == fourcc("VERT") || type == fourcc("TOPO") || type == fourcc("DIRP")))
            c.fail(std::to_string(c.remaining()) + " unread bytes at the chunk's end");
        for (size_t i = 0; i < padding; ++i)
            if (begin[length - padding + i] != 0) fail_at_byte(path_, size_t(begin - file_.data()) + length - padding + i, "non-zero chunk padding");
        r.skip(length);
        return false;
    }

    void span(BinaryReader& c, size_t kind, uint64_t& first, uint32_t& count) {
        first = c.read<uint64_t>("a span");
        count = c.read<uint32_t>("a span");
        if (first != read_[kind]) c.fail("a chunk must continue where the last one of its kind ended (entity " + std::to_string(read_[kind]) + ")");
        if (counts_[kind] - read_[kind] < count) c.fail("a chunk runs past the header's entity count");
    }

    void vertices(BinaryReader& c) {
        uint64_t first;
        uint32_t count;
        span(c, 0, first, count);
        const uint8_t encoding = c.read<uint8_t>("the vertex encoding");
        c.skip(3);
        if (encoding != 1 && encoding != 2) c.fail("unknown vertex encoding " + std::to_string(encoding));
        const size_t bytes = encoding == 1 ? 4 : 8;
        c.need(size_t(count) * 3 * bytes, "vertices");
        if (c.remaining() != size_t(count) * 3 * bytes) c.fail("the vertex chunk's size does not match its count");
        const char* p = c.pos();
        for (size_t i = 0; i < 3 * size_t(count); ++i)
            out_.points[3 * first + i] = bytes == 4 ? double(load_value<float>(p + 4 * i, false)) : load_value<double>(p + 8 * i, false);
        c.skip(size_t(count) * 3 * bytes);
        read_[0] += count;
    }

    static size_t int_size(uint8_t enc) { return enc == 1 ? 1 : enc == 2 ? 2 : enc == 4 ? 4 : 0; }
    static uint32_t load_int(const char* p, size_t size) {
        switch (size) {
            case 1: return uint8_t(*p);
            case 2: return load_value<uint16_t>(p, false);
            default: return load_value<uint32_t>(p, false);
        }
    }

    void topology(BinaryReader& c) {
        uint64_t first_raw = c.read<uint64_t>("a span");
        const uint32_t count = c.read<uint32_t>("a span");
        const uint8_t entity = c.read<uint8_t>("the topology entity");
        const uint8_t valence = c.read<uint8_t>("the valence");
        const uint8_t valence_enc = c.read<uint8_t>("the valence encoding");
        const uint8_t handle_enc = c.read<uint8_t>("the handle encoding");
        const uint64_t offset = c.read<uint64_t>("the handle offset");
        if (entity < 1 || entity > 3) c.fail("unknown topology entity " + std::to_string(entity));
        const size_t kind = entity;  // 1 edges, 2 faces, 3 cells
        if (first_raw != read_[kind]) c.fail("a chunk must continue where the last one of its kind ended");
        if (counts_[kind] - read_[kind] < count) c.fail("a chunk runs past the header's entity count");
        const size_t hsize = int_size(handle_enc);
        if (!hsize) c.fail("unknown handle encoding " + std::to_string(handle_enc));
        if (count == 0) c.fail("an empty topology chunk");
        if (kind == 1 && valence != 2) c.fail("edges need a valence of 2");
        if (topo_type_ == 1 && ((kind == 2 && valence != 3) || (kind == 3 && valence != 4)))
            c.fail("a tetrahedral file needs faces of valence 3 and cells of valence 4");
        if (topo_type_ == 2 && ((kind == 2 && valence != 4) || (kind == 3 && valence != 6)))
            c.fail("a hexahedral file needs faces of valence 4 and cells of valence 6");
        std::vector<uint32_t> valences(count, valence);
        if (valence == 0) {
            const size_t vsize = int_size(valence_enc);
            if (!vsize) c.fail("variable valences need a valence encoding");
            c.need(vsize * count, "valences");
            for (size_t i = 0; i < count; ++i) valences[i] = load_int(c.pos() + vsize * i, vsize);
            c.skip(vsize * count);
        } else if (valence_enc != 0) {
            c.fail("a fixed valence with a valence encoding");
        }
        uint64_t total = 0;
        for (uint32_t v : valences) total += v;
        if (c.remaining() != total * hsize) c.fail("the chunk holds " + std::to_string(c.remaining()) + " handle bytes, its valences need " + std::to_string(total * hsize));
        const char* p = c.pos();
        const uint64_t limit = kind == 1 ? counts_[0] : kind == 2 ? 2 * counts_[1] : 2 * counts_[2];
        IndexArray& values = kind == 1 ? out_.edges : kind == 2 ? out_.face_halfedges : out_.cell_halffaces;
        IndexArray* offsets = kind == 2 ? &out_.face_offsets : kind == 3 ? &out_.cell_offsets : nullptr;
        size_t k = 0;
        for (size_t i = 0; i < count; ++i) {
            for (uint32_t j = 0; j < valences[i]; ++j, ++k) {
                const uint64_t h = uint64_t(load_int(p + hsize * k, hsize)) + offset;
                if (h >= limit) c.fail(std::string(kind == 1 ? "an edge" : kind == 2 ? "a face" : "a cell") + " uses handle " +
                                       std::to_string(h) + " of " + std::to_string(limit));
                values.push_back(int32_t(h));
            }
            if (offsets) offsets->push_back(int32_t(values.size()));
        }
        c.skip(total * hsize);
        read_[kind] += count;
    }

    void directory(BinaryReader& c) {
        if (!props_.empty()) c.fail("a second property directory");
        while (!c.at_end()) {
            DirEntry d;
            d.reader = this;
            const uint8_t entity = c.read<uint8_t>("a property's entity");
            const auto string = [&](const char* what) {
                const uint32_t n = c.read<uint32_t>(what);
                c.need(n, what);
                std::string s(c.pos(), n);
                c.skip(n);
                return s;
            };
            d.prop.name = string("a property name");
            d.prop.file_type = string("a property type");
            string("a property default");
            if (!ovm::binary_entity(entity, d.prop.entity)) c.fail("unknown property entity " + std::to_string(entity));
            d.readable = ovm::binary_type(d.prop.file_type, d.type);
            d.prop.type = d.type;
            if (!d.readable) out_.skipped.push_back("'" + d.prop.name + "' (" + d.prop.file_type + ")");
            props_.push_back(std::move(d));
        }
    }

    void property(BinaryReader& c) {
        const uint64_t first = c.read<uint64_t>("a span");
        const uint32_t count = c.read<uint32_t>("a span");
        const uint32_t index = c.read<uint32_t>("a property index");
        if (index >= props_.size()) c.fail("a property chunk for property " + std::to_string(index) + " of " + std::to_string(props_.size()));
        DirEntry& d = props_[index];
        if (!d.readable) return;
        const uint64_t n = d.expected();
        if (first != d.filled || n - first < count) c.fail("property '" + d.prop.name + "': a chunk out of order or past its entities");
        const size_t comps = d.type.components, values = size_t(count) * comps;
        const bool real = d.type.dtype == DType::Float32 || d.type.dtype == DType::Float64;
        if (real) d.prop.reals.resize(size_t(first) * comps + values);
        else d.prop.integers.resize(size_t(first) * comps + values);
        if (d.type.dtype == DType::Bool) {
            c.need((values + 7) / 8, "bool property values");
            for (size_t i = 0; i < values; ++i) d.prop.integers[size_t(first) + i] = (uint8_t(c.pos()[i / 8]) >> (i % 8)) & 1;
            c.skip((values + 7) / 8);
        } else {
            const size_t b = d.type.file_bytes;
            c.need(values * b, "property values");
            const char* p = c.pos();
            for (size_t i = 0; i < values; ++i) {
                const char* q = p + b * i;
                const size_t o = size_t(first) * comps + i;
                if (real) {
                    d.prop.reals[o] = b == 4 ? double(load_value<float>(q, false)) : load_value<double>(q, false);
                } else {
                    int64_t x = 0;
                    switch (b) {
                        case 1: x = d.type.is_signed ? int64_t(int8_t(*q)) : int64_t(uint8_t(*q)); break;
                        case 2: x = d.type.is_signed ? int64_t(load_value<int16_t>(q, false)) : int64_t(load_value<uint16_t>(q, false)); break;
                        case 4: x = d.type.is_signed ? int64_t(load_value<int32_t>(q, false)) : int64_t(load_value<uint32_t>(q, false)); break;
                        default: x = load_value<int64_t>(q, false); break;
                    }
                    d.prop.integers[o] = x;
                }
            }
            c.skip(values * b);
        }
        d.filled = first + count;
    }

    const InputFile& file_;
    const std::string& path_;
    uint8_t topo_type_ = 0;
    uint64_t counts_[4] = {0, 0, 0, 0};
    uint64_t read_[4] = {0, 0, 0, 0};
    std::vector<DirEntry> props_;
    ovm::Parsed out_;
};

}  // namespace

std::unique_ptr<DataObject> read_ovmb(const std::string& path, const FileOptions&) {
    const InputFile file(path);
    ovm::Parsed parsed = OvmbReader(file, path).read();
    return ovm::build(std::move(parsed), path, file.data());
}

}  // namespace of::io
