#include "openflipper/plugins/file_om/om_chunks.h"

#include <OpenMesh/Core/IO/OMFormat.hh>
#include <OpenMesh/Core/IO/writer/OMWriter.hh>
#include <OpenMesh/Core/Mesh/Status.hh>

#include <cstdint>

#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/plugins/file_common/location.h"

namespace of::io {

namespace {

namespace F = OpenMesh::IO::OMFormat;
using Chunk = F::Chunk;

class ChunkWalker {
public:
    explicit ChunkWalker(const InputFile& f) : f_(f) {
        const char* d = f.data();
        mesh_ = d[2];
        version_ = uint8_t(d[3]);
        nv_ = load_value<uint32_t>(d + 4, false);
        nf_ = load_value<uint32_t>(d + 8, false);
        ne_ = load_value<uint32_t>(d + 12, false);
    }

    std::string run() {
        if (version_ > OpenMesh::IO::_OMWriter_::get_version())
            fail_at_byte(f_.path(), 3, "OM version " + F::as_string(version_) + " is newer than this OpenMesh reads");
        std::string out(f_.data(), 16);
        while (at_ + 2 <= f_.size()) {  // like OpenMesh, ignore a last odd byte
            start_ = at_;
            h_ = Chunk::Header{};
            h_ << load_value<uint16_t>(f_.data() + at_, false);  // OpenMesh's own decoding of the bit fields
            at_ += 2;
            if (h_.entity_ == Chunk::Entity_Sentinel) break;
            if (h_.name_) {  // OpenMesh's writer names custom properties only
                if (h_.type_ != Chunk::Type_Custom) bad("a name on a standard chunk");
                skip_name();
            }
            if (chunk()) out.append(f_.data() + start_, at_ - start_);
        }
        return out;
    }

private:
    [[noreturn]] void bad(const std::string& what) const {
        fail_at_byte(f_.path(), start_, "OM chunk (entity " + std::to_string(h_.entity_) + ", type " +
                                            std::to_string(h_.type_) + "): " + what);
    }
    void skip(uint64_t count, uint64_t bytes_each) {
        if (bytes_each && count > (f_.size() - at_) / bytes_each) bad("its data runs past the end of the file");
        at_ += size_t(count * bytes_each);
    }
    // Skips count elements of n components of the given size, after checking n.
    void vectors(uint64_t count, size_t n, uint64_t component_bytes) {
        if (F::dimensions(h_) != n)
            bad(std::to_string(F::dimensions(h_)) + " component(s), expected " + std::to_string(n));
        skip(count, n * component_bytes);
    }
    // Positions and normals: float or double, chosen by the bits field.
    void reals3(uint64_t count) {
        if (h_.bits_ != Chunk::Float_32 && h_.bits_ != Chunk::Float_64) bad("neither float nor double components");
        vectors(count, 3, h_.bits_ == Chunk::Float_32 ? 4 : 8);
    }
    // A length byte, then that many characters.
    void skip_name() {
        skip(1, 1);
        skip(uint8_t(f_.data()[at_ - 1]), 1);
    }
    uint64_t int_bytes() const { return uint64_t(1) << h_.bits_; }  // Integer_8 .. Integer_64

    // Skips the chunk's data; true when it is one to keep.
    bool chunk() {
        const uint64_t nh = 2 * ne_;
        const unsigned t = h_.type_;
        switch (h_.entity_) {
            case Chunk::Entity_Vertex:
                switch (t) {
                    case Chunk::Type_Pos:
                    case Chunk::Type_Normal: reals3(nv_); return true;
                    case Chunk::Type_Texcoord: vectors(nv_, 2, 4); return true;
                    case Chunk::Type_Color: vectors(nv_, 3, 1); return true;
                    case Chunk::Type_Topology: skip(nv_, int_bytes()); return true;  // a halfedge per vertex
                    case Chunk::Type_Status: return status(nv_);
                    case Chunk::Type_Custom: return custom();
                }
                break;
            case Chunk::Entity_Face:
                switch (t) {
                    case Chunk::Type_Topology: face_topology(); return true;
                    case Chunk::Type_Color: vectors(nf_, 3, 1); return true;
                    case Chunk::Type_Normal: reals3(nf_); return false;
                    case Chunk::Type_Status: return status(nf_);
                    case Chunk::Type_Custom: return custom();
                }
                break;
            case Chunk::Entity_Halfedge:
                switch (t) {
                    case Chunk::Type_Topology: skip(ne_, 6 * int_bytes()); return true;  // next, to-vertex, face per side
                    case Chunk::Type_Texcoord: vectors(nh, 2, 4); return false;
                    case Chunk::Type_Status: return status(nh);
                    case Chunk::Type_Custom: return custom();
                }
                break;
            case Chunk::Entity_Edge:
                if (t == Chunk::Type_Status) return status(ne_);
                if (t == Chunk::Type_Custom) return custom();
                break;
            case Chunk::Entity_Mesh:
                if (t == Chunk::Type_Custom) return custom();
                break;
            default: bad("unknown entity");
        }
        bad("a chunk type OpenMesh does not read for this entity");
    }
    bool status(uint64_t count) {
        vectors(count, 1, sizeof(OpenMesh::Attributes::StatusInfo::value_type));
        return false;
    }
    // [type name (version 2.2)] uint32 block size, block.
    bool custom() {
        if (version_ > F::mk_version(2, 1)) skip_name();
        skip(1, 4);
        skip(load_value<uint32_t>(f_.data() + at_ - 4, false), 1);
        return false;
    }
    void face_topology() {
        if (version_ >= F::mk_version(2, 0)) return skip(nf_, int_bytes());  // a halfedge per face
        if (mesh_ != 'P') return skip(nf_, (mesh_ == 'T' ? 3 : 4) * int_bytes());
        for (uint64_t i = 0; i < nf_; ++i) {  // a 16-bit corner count, then the vertex indices
            skip(1, 2);
            skip(load_value<uint16_t>(f_.data() + at_ - 2, false), int_bytes());
        }
    }

    const InputFile& f_;
    char mesh_ = 0;
    uint8_t version_ = 0;
    uint64_t nv_ = 0, nf_ = 0, ne_ = 0;
    size_t at_ = 16, start_ = 16;
    Chunk::Header h_{};
};

}  // namespace

std::string om_chunks_to_read(const InputFile& f) { return ChunkWalker(f).run(); }

}  // namespace of::io
