#include <cstring>
#include <vector>

#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/plugins/file_ovm/ovm_io.h"
#include "openflipper/plugins/file_ovm/ovm_properties.h"
#include "openflipper/plugins/file_volume_common/volume_export.h"

namespace of::io {

using namespace volume;

namespace {

class Chunk {
public:
    template <class T>
    void put(T v) {
        const size_t at = bytes_.size();
        bytes_.resize(at + sizeof(T));
        std::memcpy(bytes_.data() + at, &v, sizeof(T));  // little-endian hosts (as OpenVolumeMesh writes)
    }
    void put_string(const std::string& s) {
        put(uint32_t(s.size()));
        bytes_.insert(bytes_.end(), s.begin(), s.end());
    }
    void put_bytes(const void* p, size_t n) {
        const auto* c = static_cast<const char*>(p);
        bytes_.insert(bytes_.end(), c, c + n);
    }
    // The unsigned integer v in `size` bytes.
    void put_int(uint32_t v, size_t size) {
        if (size == 1) put(uint8_t(v));
        else if (size == 2) put(uint16_t(v));
        else put(uint32_t(v));
    }
    void write(OutputFile& out, const char* type) const {
        const size_t padded = (bytes_.size() + 7) & ~size_t(7);
        out.put(std::string_view(type, 4));
        out.put_binary(uint8_t(0));                           // version
        out.put_binary(uint8_t(padded - bytes_.size()));      // padding
        out.put_binary(uint8_t(0));                           // compression
        out.put_binary(uint8_t(1));                           // mandatory
        out.put_binary(uint64_t(padded));
        out.put(std::string_view(bytes_.data(), bytes_.size()));
        for (size_t i = bytes_.size(); i < padded; ++i) out.put('\0');
    }

private:
    std::vector<char> bytes_;
};

// OpenVolumeMesh's choice: the smallest encoding that holds the count.
uint8_t encoding_for(uint64_t n) { return n <= 0xff ? 1 : n <= 0xffff ? 2 : 4; }

void topo_chunk(OutputFile& out, uint8_t entity, size_t count, const IndexArray* offsets, const IndexArray& values,
                uint64_t handle_count, uint8_t fixed_valence) {
    if (count == 0) return;
    Chunk c;
    c.put(uint64_t(0)), c.put(uint32_t(count)), c.put(entity);
    uint8_t valence = fixed_valence;
    uint32_t max_valence = 0;
    if (offsets) {
        uint32_t lo = UINT32_MAX;
        for (size_t i = 0; i < count; ++i) {
            const uint32_t v = uint32_t((*offsets)[i + 1] - (*offsets)[i]);
            lo = std::min(lo, v), max_valence = std::max(max_valence, v);
        }
        valence = lo == max_valence && lo <= 255 ? uint8_t(lo) : 0;
    }
    const uint8_t venc = valence ? 0 : encoding_for(max_valence), henc = encoding_for(handle_count);
    c.put(valence), c.put(venc), c.put(henc), c.put(uint64_t(0));
    if (!valence)
        for (size_t i = 0; i < count; ++i) c.put_int(uint32_t((*offsets)[i + 1] - (*offsets)[i]), venc);
    for (int32_t h : values) c.put_int(uint32_t(h), henc);
    c.write(out, "TOPO");
}

}  // namespace

void write_ovmb(const DataObject& obj, const std::string& path, const FileOptions&) {
    const VolumeMeshObject& vm = volume_to_write(obj, "OpenVolumeMesh .ovmb");
    const auto faces = vm.faces();
    const auto edges = vm.edges();
    const size_t nv = vm.n_vertices(), ne = edges->n_edges(), nf = faces->n_faces(), nc = faces->n_cells();
    const uint8_t topo = vm.required_shape() == &tetrahedron() ? 1 : vm.required_shape() == &hexahedron() ? 2 : 0;

    OutputFile out(path);
    static const unsigned char magic[8] = {'O', 'V', 'M', 'B', '\n', '\r', '\n', 0xff};
    out.put(std::string_view(reinterpret_cast<const char*>(magic), 8));
    out.put_binary(uint8_t(1)), out.put_binary(uint8_t(1)), out.put_binary(uint8_t(3)), out.put_binary(topo);
    out.put_binary(uint32_t(0));
    out.put_binary(uint64_t(nv)), out.put_binary(uint64_t(ne)), out.put_binary(uint64_t(nf)), out.put_binary(uint64_t(nc));

    std::vector<const Property*> props;
    Chunk dir;
    for (Entity e : {Entity::Vertex, Entity::Edge, Entity::Face, Entity::Cell, Entity::HalfEdge, Entity::HalfFace, Entity::Mesh})
        for (const Property& p : vm.properties().of(e)) {
            const std::string type = ovm::binary_name(p);
            ovm::PropType t;
            ovm::binary_type(type, t);
            dir.put(ovm::binary_entity_code(e));
            dir.put_string(p.name);
            dir.put_string(type);
            dir.put_string(std::string(t.file_bytes ? t.file_bytes * t.components : 1, '\0'));  // the default value: zero
            props.push_back(&p);
        }
    if (!props.empty()) dir.write(out, "DIRP");

    if (nv) {
        Chunk v;
        v.put(uint64_t(0)), v.put(uint32_t(nv)), v.put(uint8_t(2)), v.put(uint8_t(0)), v.put(uint16_t(0));
        v.put_bytes(vm.points().data(), 3 * nv * sizeof(double));
        v.write(out, "VERT");
    }
    topo_chunk(out, 1, ne, nullptr, edges->edges, nv, 2);
    topo_chunk(out, 2, nf, &faces->face_offsets, edges->face_halfedges, 2 * ne, 0);
    topo_chunk(out, 3, nc, &faces->cell_offsets, faces->cell_halffaces, 2 * nf, 0);

    for (size_t index = 0; index < props.size(); ++index) {
        const Property& p = *props[index];
        if (p.count() == 0) continue;
        ovm::PropType t;
        ovm::binary_type(ovm::binary_name(p), t);
        Chunk c;
        c.put(uint64_t(0)), c.put(uint32_t(p.count())), c.put(uint32_t(index));
        const size_t values = p.count() * p.components;
        if (t.dtype == DType::Bool) {
            for (size_t i = 0; i < values; i += 8) {
                uint8_t bits = 0;
                for (size_t b = 0; b < 8 && i + b < values; ++b) bits |= uint8_t((p.as<uint8_t>()[i + b] ? 1 : 0) << b);
                c.put(bits);
            }
        } else {
            for (size_t i = 0; i < values; ++i) {
                const double x = property_value(p, i);
                switch (t.file_bytes) {
                    case 1: c.put(uint8_t(int64_t(x))); break;
                    case 2: c.put(uint16_t(int64_t(x))); break;
                    case 4:
                        if (t.dtype == DType::Float32) c.put(p.as<float>()[i]);
                        else if (t.is_signed) c.put(int32_t(int64_t(x)));
                        else c.put(uint32_t(int64_t(x)));
                        break;
                    default:
                        if (t.dtype == DType::Float64) c.put(p.as<double>()[i]);
                        else c.put(p.dtype == DType::Int64 ? p.as<int64_t>()[i] : int64_t(x));
                        break;
                }
            }
        }
        c.write(out, "PROP");
    }
    Chunk().write(out, "EOF ");
    out.close();
    if (vm.surface_elements().size())
        Logger::instance().warning("file_ovm", written_path(path) + ": " + std::to_string(vm.surface_elements().size()) +
                                                   " surface elements not written (OpenVolumeMesh files have no place for them)");
}

}  // namespace of::io
