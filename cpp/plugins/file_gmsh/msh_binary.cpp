// The binary sections of MSH 2.x and 4.1 (see msh_reader.h).
#include <cstring>
#include <limits>

#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_gmsh/msh_reader.h"
#include "openflipper/plugins/file_volume_common/number_block.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::io::msh {

using volume::detail::parallel_for_each;

namespace {

// The ASCII count line of a 2.x binary section ("1234\n").
size_t count_line(BinaryReader& r, const char* what) {
    int64_t v = 0;
    const char* p = r.pos();
    const char* end = p + r.remaining();
    while (p < end && (*p == ' ' || *p == '\r' || *p == '\n')) ++p;
    const char* q = parse_int(p, end, v);
    if (!q || v < 0) r.fail(std::string("expected ") + what);
    while (q < end && (*q == ' ' || *q == '\r')) ++q;
    if (q < end && *q == '\n') ++q;
    r.skip(size_t(q - r.pos()));
    return size_t(v);
}

// Bounds an untrusted count by the bytes left (each item needs at least `bytes`).
size_t plausible(BinaryReader& r, uint64_t n, size_t bytes, const char* what) {
    if (bytes && n > r.remaining() / bytes)
        r.fail(std::string(what) + ": the count " + std::to_string(n) + " needs more bytes than the file has left");
    return size_t(n);
}

}  // namespace

const char* MshReader::entities_binary(const char* b) {
    BinaryReader r(file_.data(), b, file_.end(), path_, big_endian_);
    uint64_t counts[4];
    for (auto& c : counts) c = r.read<uint64_t>("the entity counts");
    for (int dim = 0; dim < 4; ++dim) {
        const size_t n = plausible(r, counts[dim], 4, "$Entities");
        for (size_t k = 0; k < n; ++k) {
            const int tag = r.read<int32_t>("an entity tag");
            r.skip(dim == 0 ? 24 : 48, "an entity's coordinates");
            const size_t np = plausible(r, r.read<uint64_t>("a physical tag count"), 4, "$Entities");
            std::vector<int32_t> phys(np);
            for (auto& x : phys) x = r.read<int32_t>("a physical tag");
            if (dim > 0) {
                const size_t nb = plausible(r, r.read<uint64_t>("a bounding entity count"), 4, "$Entities");
                r.skip(4 * nb, "bounding entities");
            }
            entity_physicals_[{dim, tag}] = std::move(phys);
        }
    }
    return r.pos();
}

const char* MshReader::nodes_binary(const char* b) {
    BinaryReader r(file_.data(), b, file_.end(), path_, big_endian_);
    if (version_[0] != '4') {
        const size_t n = plausible(r, count_line(r, "the node count"), 28, "$Nodes");
        d_.points.resize(3 * n);
        r.need(28 * n, "the nodes");
        const char* p = r.pos();
        int64_t max_tag = 0;
        for (size_t i = 0; i < n; ++i) max_tag = std::max<int64_t>(max_tag, load_value<int32_t>(p + 28 * i, big_endian_));
        if (nodes_.dense_for(max_tag, n)) nodes_.reserve_dense(max_tag);
        for (size_t i = 0; i < n; ++i) {
            nodes_.add(load_value<int32_t>(p + 28 * i, big_endian_), int32_t(i));
            for (size_t a = 0; a < 3; ++a) d_.points[3 * i + a] = load_value<double>(p + 28 * i + 4 + 8 * a, big_endian_);
        }
        r.skip(28 * n);
        return r.pos();
    }
    const uint64_t blocks = r.read<uint64_t>("the node block count");
    const size_t total = plausible(r, r.read<uint64_t>("the node count"), 32, "$Nodes");
    r.read<uint64_t>("the smallest node tag");
    const uint64_t max_tag = r.read<uint64_t>("the largest node tag");
    if (max_tag < uint64_t(std::numeric_limits<int64_t>::max()) && nodes_.dense_for(int64_t(max_tag), total))
        nodes_.reserve_dense(int64_t(max_tag));
    d_.points.resize(3 * total);
    size_t at = 0;
    for (uint64_t blk = 0; blk < blocks; ++blk) {
        const int32_t dim = r.read<int32_t>("a node block's dimension");
        r.read<int32_t>("a node block's entity");
        const int32_t parametric = r.read<int32_t>("a node block's parametric flag");
        const size_t n = plausible(r, r.read<uint64_t>("a node block's count"), 32, "$Nodes");
        if (at + n > total) r.fail("$Nodes: more nodes in the blocks than the " + std::to_string(total) + " the header says");
        const size_t per = 3 + (parametric ? size_t(std::max(dim, 0)) : 0);
        r.need(8 * n + 8 * per * n, "a node block");
        const char* tags = r.pos();
        for (size_t k = 0; k < n; ++k) nodes_.add(int64_t(load_value<uint64_t>(tags + 8 * k, big_endian_)), int32_t(at + k));
        const char* xyz = tags + 8 * n;
        parallel_for_each(n, [&](size_t k) {
            for (size_t a = 0; a < 3; ++a) d_.points[3 * (at + k) + a] = load_value<double>(xyz + 8 * (k * per + a), big_endian_);
        });
        r.skip(8 * n + 8 * per * n);
        at += n;
    }
    if (at != total) r.fail("$Nodes: the header says " + std::to_string(total) + " nodes, the blocks hold " + std::to_string(at));
    return r.pos();
}

const char* MshReader::elements_binary(const char* b) {
    BinaryReader r(file_.data(), b, file_.end(), path_, big_endian_);
    if (version_[0] != '4') {
        const size_t n = plausible(r, count_line(r, "the element count"), 12, "$Elements");
        size_t seen = 0;
        std::vector<int64_t> tags(1024);
        while (seen < n) {
            const int32_t code = r.read<int32_t>("an element block's type");
            const size_t follow = plausible(r, uint64_t(uint32_t(r.read<int32_t>("an element block's count"))), 4, "$Elements");
            const int32_t ntags = r.read<int32_t>("an element block's tag count");
            const ElementType* t = element_type(code);
            if (!t) r.fail("element type " + std::to_string(code) + " is not known");
            if (ntags < 0 || seen + follow > n) r.fail("$Elements: bad element block header");
            const size_t per = 1 + size_t(ntags) + size_t(t->nodes);
            r.need(4 * per * follow, "an element block");
            const char* p = r.pos();
            for (size_t e = 0; e < follow; ++e) {
                const char* rec = p + 4 * per * e;
                const int64_t tag = load_value<int32_t>(rec, big_endian_);
                const int32_t physical = ntags >= 1 ? load_value<int32_t>(rec + 4, big_endian_) : 0;
                const int32_t geometrical = ntags >= 2 ? load_value<int32_t>(rec + 8, big_endian_) : 0;
                for (int k = 0; k < t->corners; ++k)
                    tags[size_t(k)] = load_value<int32_t>(rec + 4 * (1 + size_t(ntags) + size_t(k)), big_endian_);
                if (t->dim >= 2)
                    add_element(*t, tags.data(), physical, geometrical, tag, rec);
                else
                    note_type(*t, 1);
            }
            r.skip(4 * per * follow);
            seen += follow;
        }
        return r.pos();
    }
    const uint64_t blocks = r.read<uint64_t>("the element block count");
    const uint64_t total = r.read<uint64_t>("the element count");
    r.skip(16, "the element tag range");
    uint64_t seen = 0;
    for (uint64_t blk = 0; blk < blocks; ++blk) {
        const int32_t dim = r.read<int32_t>("an element block's dimension");
        const int32_t entity = r.read<int32_t>("an element block's entity");
        const int32_t code = r.read<int32_t>("an element block's type");
        const ElementType* t = element_type(code);
        if (!t) r.fail("element type " + std::to_string(code) + " is not known");
        const size_t n = plausible(r, r.read<uint64_t>("an element block's count"), 8 * (1 + size_t(t->nodes)), "$Elements");
        const size_t stride = 1 + size_t(t->nodes);
        r.need(8 * stride * n, "an element block");
        const char* p = r.pos();
        const bool big = big_endian_;
        add_block(*t, n, [p, stride, big](size_t el, size_t k) { return int64_t(load_value<uint64_t>(p + 8 * (el * stride + k), big)); },
                  physical_of(dim, entity), entity, p);
        r.skip(8 * stride * n);
        seen += n;
    }
    if (seen != total) r.fail("$Elements: the header says " + std::to_string(total) + " elements, the blocks hold " + std::to_string(seen));
    return r.pos();
}

const char* MshReader::data_binary(const std::string& section, const char* b) {
    const char* p = b;
    const DataHeader h = data_header(p, file_.end());
    BinaryReader r(file_.data(), p, file_.end(), path_, big_endian_);
    const size_t comps = size_t(h.components);
    const size_t n = plausible(r, uint64_t(h.count), 4 + 8 * comps, ("$" + section).c_str());
    r.need(n * (4 + 8 * comps), "data rows");
    std::vector<int64_t> tags(n);
    std::vector<double> values(n * comps);
    const char* q = r.pos();
    for (size_t k = 0; k < n; ++k) {
        const char* row = q + k * (4 + 8 * comps);
        tags[k] = load_value<int32_t>(row, big_endian_);
        for (size_t c = 0; c < comps; ++c) values[k * comps + c] = load_value<double>(row + 4 + 8 * c, big_endian_);
    }
    r.skip(n * (4 + 8 * comps));
    store_data(section, h, tags, values, p);
    return r.pos();
}

}  // namespace of::io::msh
