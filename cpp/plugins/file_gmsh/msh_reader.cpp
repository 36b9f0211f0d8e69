#include "openflipper/plugins/file_gmsh/msh_reader.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_gmsh/msh_io.h"
#include "openflipper/plugins/file_volume_common/number_block.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::io {

using namespace volume;
using volume::detail::parallel_for_each;

namespace msh {

namespace {

constexpr const char* kPlugin = "file_gmsh";

const char* line_end(const char* p, const char* end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
    return nl ? nl : end;
}
const char* next_line(const char* p, const char* end) {
    const char* e = line_end(p, end);
    return e < end ? e + 1 : end;
}
std::string trimmed(const char* b, const char* e) {
    while (b < e && (*b == ' ' || *b == '\t')) ++b;
    while (e > b && (e[-1] == '\r' || e[-1] == ' ' || e[-1] == '\t')) --e;
    return std::string(b, e);
}
// The first line at or after p that starts with "$End" (a section's end), or end.
const char* find_section_end(const char* p, const char* end) {
    for (;;) {
        if (end - p >= 4 && std::memcmp(p, "$End", 4) == 0) return p;
        const char* q = static_cast<const char*>(memmem(p, size_t(end - p), "\n$End", 5));
        if (!q) return end;
        return q + 1;
    }
}

}  // namespace

void NodeIndex::compact(size_t n) {
    if (n == 0 || sparse_.size() || dense_.empty()) return;
    int64_t first = -1;
    for (size_t t = 0; t < dense_.size(); ++t)
        if (dense_[t] >= 0) {
            first = int64_t(t);
            break;
        }
    if (first < 0 || size_t(first) + n > dense_.size()) return;
    for (size_t i = 0; i < n; ++i)
        if (dense_[size_t(first) + i] != int32_t(i)) return;
    for (size_t t = size_t(first) + n; t < dense_.size(); ++t)
        if (dense_[t] >= 0) return;
    first_ = first, run_ = int64_t(n);
    dense_ = {};
}

void NodeIndex::add(int64_t tag, int32_t index) {
    if (tag >= 0 && size_t(tag) < dense_.size())
        dense_[size_t(tag)] = index;
    else
        sparse_[tag] = index;
}

void MshReader::fail(const char* at, const std::string& what) const { fail_at_line(path_, file_.data(), at, what); }
void MshReader::fail_byte(const char* at, const std::string& what) const {
    fail_at_byte(path_, size_t(at - file_.data()), what);
}

VolumeData MshReader::read() {
    const char* p = file_.data();
    const char* end = file_.end();
    if (end - p < 11 || std::memcmp(p, "$MeshFormat", 11) != 0)
        fail(p, "not a Gmsh .msh file: it does not start with $MeshFormat");
    bool have_elements = false;
    size_t junk_lines = 0;
    while (p < end) {
        const char* le = line_end(p, end);
        const std::string line = trimmed(p, le);
        if (line.empty()) {
            p = next_line(p, end);
            continue;
        }
        if (line[0] != '$') {
            ++junk_lines;
            p = next_line(p, end);
            continue;
        }
        const std::string name = line.substr(1);
        const char* body = next_line(p, end);
        if (name == "MeshFormat") {
            p = read_format(body);
            continue;
        }
        if (version_.empty()) fail(p, "$" + name + " before $MeshFormat");
        if ((name == "Nodes" || name == "Elements") && version_.rfind("4.0", 0) == 0)
            fail(p, "MSH 4.0 is not supported (it differs from 4.1 in every section): save the file as MSH 4.1 or 2.2");
        if (name == "Elements" && !have_nodes_) fail(p, "$Elements before $Nodes");
        if (binary_ && (name == "Nodes" || name == "Elements" || name == "Entities" || name == "NodeData" ||
                        name == "ElementData")) {
            const char* q = name == "Nodes"      ? nodes_binary(body)
                            : name == "Elements" ? elements_binary(body)
                            : name == "Entities" ? entities_binary(body)
                                                 : data_binary(name, body);
            if (q < end && *q == '\n') ++q;
            const std::string want = "$End" + name;
            if (size_t(end - q) < want.size() || std::memcmp(q, want.data(), want.size()) != 0)
                fail_byte(q, "$" + name + ": expected " + want + " after the data (the counts disagree with the data)");
            if (name == "Nodes") nodes_.compact(d_.n_vertices());
            have_nodes_ |= name == "Nodes";
            have_elements |= name == "Elements";
            p = next_line(q, end);
            continue;
        }
        const char* e = find_section_end(body, end);
        if (e == end) fail(p, "$" + name + " has no $End" + name);
        const std::string closing = trimmed(e, line_end(e, end));
        if (closing != "$End" + name)
            d_.warnings.push_back("$" + name + " ends with '" + closing + "', read as $End" + name);
        if (name == "Nodes") {
            nodes_ascii(body, e);
            nodes_.compact(d_.n_vertices());
            have_nodes_ = true;
        } else if (name == "Elements") {
            elements_ascii(body, e);
            have_elements = true;
        } else if (name == "PhysicalNames") {
            physical_names(body, e);
        } else if (name == "Entities") {
            entities_ascii(body, e);
        } else if (name == "NodeData" || name == "ElementData") {
            data_ascii(name, body, e);
        } else {
            skipped_.push_back("$" + name);
        }
        p = next_line(e, end);
    }
    if (!have_nodes_) fail(file_.data(), "no $Nodes section");
    if (!have_elements) fail(file_.data(), "no $Elements section");

    if (!cell_physical_.empty()) {
        d_.properties.add(Entity::Cell, "gmsh:physical", NdArray::copy_of(cell_physical_.data(), {int64_t(cell_physical_.size())}));
        d_.properties.add(Entity::Cell, "gmsh:geometrical",
                          NdArray::copy_of(cell_geometrical_.data(), {int64_t(cell_geometrical_.size())}));
    }
    if (!surface_physical_.empty()) {
        d_.properties.add(Entity::SurfaceElement, "gmsh:physical",
                          NdArray::copy_of(surface_physical_.data(), {int64_t(surface_physical_.size())}));
        d_.properties.add(Entity::SurfaceElement, "gmsh:geometrical",
                          NdArray::copy_of(surface_geometrical_.data(), {int64_t(surface_geometrical_.size())}));
    }
    for (auto [code, n] : higher_order_by_code_) {
        const ElementType* t = element_type(code);
        d_.warnings.push_back(std::to_string(n) + " order-" + std::to_string(t->order) + " " + t->name + " elements (" +
                              std::to_string(t->nodes) + " nodes) read as their " + std::to_string(t->corners) +
                              " corners; their other nodes stay as vertices no cell uses");
    }
    static const char* kDim[] = {"point", "line"};
    for (auto [dim, n] : dropped_by_dim_)
        d_.warnings.push_back("dropped " + std::to_string(n) + " " + kDim[dim] + " elements (only surfaces and volumes are kept)");
    if (multi_physical_entities_)
        d_.warnings.push_back(std::to_string(multi_physical_entities_) +
                              " entities have several physical tags: their elements keep the first");
    if (junk_lines) d_.warnings.push_back("ignored " + std::to_string(junk_lines) + " lines outside any section");
    if (!skipped_.empty()) {
        std::string s = "skipped sections";
        for (size_t i = 0; i < skipped_.size(); ++i) s += (i ? ", " : " ") + skipped_[i];
        d_.warnings.push_back(s);
    }
    return std::move(d_);
}

const char* MshReader::read_format(const char* body) {
    const char* end = file_.end();
    const char* le = line_end(body, end);
    TextCursor cur{path_, file_.data(), body, le};
    version_ = cur.word();
    const int64_t type = cur.integer("the file type (0 ASCII, 1 binary)");
    const int64_t size = cur.integer("the data size");
    if (version_.empty() || !(version_[0] == '2' || version_[0] == '4'))
        fail(body, "MSH version '" + version_ + "' is not supported (2.x and 4.1 are)");
    if (type != 0 && type != 1) fail(body, "file type " + std::to_string(type) + " (0 ASCII or 1 binary)");
    if (size != 8) fail(body, "data size " + std::to_string(size) + " (only 8-byte sizes are read)");
    binary_ = type == 1;
    const char* p = next_line(body, end);
    if (binary_) {
        if (end - p < 4) fail_byte(p, "$MeshFormat: the binary one (4 bytes) is missing");
        int32_t one;
        std::memcpy(&one, p, 4);
        if (one == 1)
            big_endian_ = false;
        else if (one == 0x01000000)
            big_endian_ = true;
        else
            fail_byte(p, "$MeshFormat: expected the integer 1 of binary files, found " + std::to_string(one));
        p += 4;
        if (p < end && *p == '\n') ++p;
    }
    const std::string closing = trimmed(p, line_end(p, end));
    if (closing != "$EndMeshFormat") fail(p, "$MeshFormat: expected $EndMeshFormat, found '" + closing.substr(0, 40) + "'");
    return next_line(p, end);
}

void MshReader::physical_names(const char* b, const char* e) {
    TextCursor cur{path_, file_.data(), b, e};
    const int64_t n = cur.integer("the number of physical names");
    for (int64_t i = 0; i < n; ++i) {
        VolumeGroupName g;
        g.dim = int(cur.integer("the dimension of a physical name"));
        g.id = int(cur.integer("the tag of a physical name"));
        std::string rest = cur.rest_of_line();
        if (rest.size() >= 2 && rest.front() == '"' && rest.back() == '"') rest = rest.substr(1, rest.size() - 2);
        g.name = rest;
        d_.groups.push_back(std::move(g));
    }
}

void MshReader::entities_ascii(const char* b, const char* e) {
    const auto nums = parse_reals(path_, file_.data(), b, e);
    size_t i = 0;
    const auto take = [&]() {
        if (i >= nums.size()) fail(e, "$Entities: the counts run past the section's end");
        return nums[i++];
    };
    // Counts and tags are whole numbers in range: a cast of anything else is undefined.
    const auto take_int = [&](const char* what, double lo, double hi) {
        const double x = take();
        if (x != std::floor(x) || x < lo || x > hi)
            fail(b, std::string("$Entities: ") + what + " " + std::to_string(x) + " is not a whole number in range");
        return int64_t(x);
    };
    const auto take_count = [&](const char* what) { return size_t(take_int(what, 0, double(nums.size()))); };
    constexpr double kIntMax = 2147483647.0;
    size_t counts[4];
    for (auto& c : counts) c = take_count("an entity count");
    for (int dim = 0; dim < 4; ++dim)
        for (size_t k = 0; k < counts[dim]; ++k) {
            const int tag = int(take_int("an entity tag", -kIntMax, kIntMax));
            i += dim == 0 ? 3 : 6;  // point coordinates or bounding box
            const size_t np = take_count("a physical-tag count");
            std::vector<int32_t> phys;
            for (size_t j = 0; j < np; ++j) phys.push_back(int32_t(take_int("a physical tag", -kIntMax, kIntMax)));
            if (dim > 0) i += take_count("a bounding-entity count");
            entity_physicals_[{dim, tag}] = std::move(phys);
        }
}

int32_t MshReader::physical_of(int dim, int entity) {
    auto it = entity_physicals_.find({dim, entity});
    if (it == entity_physicals_.end() || it->second.empty()) return 0;
    if (it->second.size() > 1) {
        ++multi_physical_entities_;
        it->second.erase(it->second.begin() + 1, it->second.end());
    }
    return it->second[0];
}

void MshReader::nodes_ascii(const char* b, const char* e) {
    const auto nums = parse_reals(path_, file_.data(), b, e);
    if (nums.empty()) fail(b, "$Nodes: no node count");
    const bool v4 = version_[0] == '4';
    const auto as_tag = [&](double x, const char* what) {
        if (x != std::floor(x) || x < 0 || x > 9.0e15) fail(b, std::string("$Nodes: ") + what + " " + std::to_string(x) + " is not a tag");
        return int64_t(x);
    };
    if (!v4) {
        const size_t n = size_t(as_tag(nums[0], "the count"));
        if (nums.size() != 1 + 4 * n)
            fail(nums.size() < 1 + 4 * n ? e : token_position(b, e, 1 + 4 * n),
                 "$Nodes: the count says " + std::to_string(n) + " nodes (4 numbers each), the section holds " +
                     std::to_string(nums.size() - 1) + " numbers");
        d_.points.resize(3 * n);
        int64_t max_tag = 0;
        for (size_t i = 0; i < n; ++i) max_tag = std::max(max_tag, as_tag(nums[1 + 4 * i], "the node tag"));
        if (nodes_.dense_for(max_tag, n)) nodes_.reserve_dense(max_tag);
        for (size_t i = 0; i < n; ++i) {
            nodes_.add(int64_t(nums[1 + 4 * i]), int32_t(i));
            for (size_t a = 0; a < 3; ++a) d_.points[3 * i + a] = nums[2 + 4 * i + a];
        }
        return;
    }
    if (nums.size() < 4) fail(e, "$Nodes: the header needs 4 numbers");
    const size_t blocks = size_t(as_tag(nums[0], "the block count")), total = size_t(as_tag(nums[1], "the node count"));
    const int64_t max_tag = as_tag(nums[3], "the largest node tag");
    if (total > nums.size() / 4) fail(b, "$Nodes: the header says " + std::to_string(total) + " nodes, the section holds only " + std::to_string(nums.size()) + " numbers");
    if (nodes_.dense_for(max_tag, total)) nodes_.reserve_dense(max_tag);
    d_.points.resize(3 * total);
    size_t i = 4, at = 0;
    for (size_t blk = 0; blk < blocks; ++blk) {
        if (i + 4 > nums.size()) fail(e, "$Nodes: block " + std::to_string(blk + 1) + " of " + std::to_string(blocks) + " is missing");
        const int dim = int(as_tag(nums[i], "the block's dimension"));
        if (dim > 3) fail(token_position(b, e, i), "$Nodes: block " + std::to_string(blk + 1) + " has dimension " + std::to_string(dim));
        const bool parametric = nums[i + 2] != 0;
        const size_t n = size_t(as_tag(nums[i + 3], "the block's node count"));
        i += 4;
        const size_t per = 3 + (parametric ? size_t(dim) : 0);
        if (at + n > total) fail(token_position(b, e, i - 1), "$Nodes: more nodes in the blocks than the " + std::to_string(total) + " the header says");
        if (i + n * (1 + per) > nums.size()) fail(e, "$Nodes: block " + std::to_string(blk + 1) + " ends early");
        for (size_t k = 0; k < n; ++k) nodes_.add(as_tag(nums[i + k], "the node tag"), int32_t(at + k));
        i += n;
        parallel_for_each(n, [&](size_t k) {
            for (size_t a = 0; a < 3; ++a) d_.points[3 * (at + k) + a] = nums[i + k * per + a];
        });
        i += n * per;
        at += n;
    }
    if (at != total) fail(e, "$Nodes: the header says " + std::to_string(total) + " nodes, the blocks hold " + std::to_string(at));
    if (i != nums.size()) fail(token_position(b, e, i), "$Nodes: more numbers than the blocks say");
}

void MshReader::note_type(const ElementType& t, size_t n) {
    if (t.dim < 2) dropped_by_dim_[t.dim] += n;
    if (t.dim >= 2 && t.order > 1) higher_order_by_code_[t.code] += n;
}

void MshReader::add_element(const ElementType& t, const int64_t* node_tags, int32_t physical, int32_t geometrical,
                            int64_t element_tag, const char* where) {
    note_type(t, 1);
    if (t.dim < 2) return;
    int32_t v[8];
    for (int k = 0; k < t.corners; ++k) {
        v[k] = nodes_.find(node_tags[k]);
        if (v[k] < 0)
            fail(where, "element " + std::to_string(element_tag) + " uses node " + std::to_string(node_tags[k]) +
                            ", which $Nodes does not list");
    }
    if (t.dim == 3) {
        CellBlock& blk = d_.block(t.cell);
        blk.vertices.insert(blk.vertices.end(), v, v + t.corners);
        cell_physical_.push_back(physical), cell_geometrical_.push_back(geometrical), cell_tags_.push_back(element_tag);
    } else {
        d_.surface.vertices.insert(d_.surface.vertices.end(), v, v + t.corners);
        d_.surface.offsets.push_back(int32_t(d_.surface.vertices.size()));
        surface_physical_.push_back(physical), surface_geometrical_.push_back(geometrical), surface_tags_.push_back(element_tag);
    }
}

void MshReader::elements_ascii(const char* b, const char* e) {
    const auto nums = parse_integers(path_, file_.data(), b, e);
    const auto at = [&](size_t i) { return token_position(b, e, i); };
    if (nums.empty()) fail(b, "$Elements: no element count");
    size_t i = 0;
    if (version_[0] != '4') {
        const size_t n = size_t(nums[0]);
        i = 1;
        for (size_t k = 0; k < n; ++k) {
            if (i + 3 > nums.size()) fail(e, "$Elements: the count says " + std::to_string(n) + " elements, the section ends after " + std::to_string(k));
            const int64_t tag = nums[i], code = nums[i + 1], ntags = nums[i + 2];
            const ElementType* t = element_type(int(code));
            if (!t) fail(at(i + 1), "element " + std::to_string(tag) + " has the unknown type " + std::to_string(code));
            if (ntags < 0 || i + 3 + size_t(ntags) + size_t(t->nodes) > nums.size())
                fail(e, "$Elements: element " + std::to_string(tag) + " runs past the section's end");
            const int32_t physical = ntags >= 1 ? int32_t(nums[i + 3]) : 0;
            const int32_t geometrical = ntags >= 2 ? int32_t(nums[i + 4]) : 0;
            const size_t first = i + 3 + size_t(ntags);
            if (t->dim >= 2) {
                for (int c = 0; c < t->corners; ++c)
                    if (nodes_.find(nums[first + size_t(c)]) < 0) add_element(*t, &nums[first], physical, geometrical, tag, at(first + size_t(c)));
                add_element(*t, &nums[first], physical, geometrical, tag, at(i));
            } else {
                note_type(*t, 1);
            }
            i = first + size_t(t->nodes);
        }
        if (i != nums.size()) fail(at(i), "$Elements: more numbers than the count of " + std::to_string(n) + " elements says");
        return;
    }
    if (nums.size() < 4) fail(e, "$Elements: the header needs 4 numbers");
    const size_t blocks = size_t(nums[0]), total = size_t(nums[1]);
    i = 4;
    size_t seen = 0;
    for (size_t blk = 0; blk < blocks; ++blk) {
        if (i + 4 > nums.size()) fail(e, "$Elements: block " + std::to_string(blk + 1) + " of " + std::to_string(blocks) + " is missing");
        const int dim = int(nums[i]), entity = int(nums[i + 1]), code = int(nums[i + 2]);
        if (nums[i + 3] < 0 || size_t(nums[i + 3]) > nums.size()) fail(at(i + 3), "$Elements: block " + std::to_string(blk + 1) + " has an impossible element count");
        const size_t n = size_t(nums[i + 3]);
        const ElementType* t = element_type(code);
        if (!t) fail(at(i + 2), "$Elements: block " + std::to_string(blk + 1) + " has the unknown element type " + std::to_string(code));
        if (t->dim != dim) fail(at(i), "$Elements: block of " + std::string(t->name) + "s on an entity of dimension " + std::to_string(dim));
        i += 4;
        const size_t stride = 1 + size_t(t->nodes);
        if (i + n * stride > nums.size()) fail(e, "$Elements: block " + std::to_string(blk + 1) + " ends early");
        const int64_t* rec = &nums[i];
        add_block(*t, n, [rec, stride](size_t el, size_t k) { return rec[el * stride + k]; }, physical_of(dim, entity), entity, at(i));
        i += n * stride;
        seen += n;
    }
    if (seen != total) fail(e, "$Elements: the header says " + std::to_string(total) + " elements, the blocks hold " + std::to_string(seen));
    if (i != nums.size()) fail(at(i), "$Elements: more numbers than the blocks say");
}

MshReader::DataHeader MshReader::data_header(const char*& p, const char* e) {
    TextCursor cur{path_, file_.data(), p, e};
    DataHeader h;
    const int64_t n_strings = cur.integer("the number of string tags");
    cur.next_line();
    for (int64_t k = 0; k < n_strings; ++k) {
        if (cur.at_end()) cur.fail("the file ends inside the " + std::to_string(n_strings) + " string tags");
        std::string s = cur.rest_of_line();
        if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
        if (k == 0) h.name = s;
    }
    const int64_t n_reals = cur.integer("the number of real tags");
    for (int64_t k = 0; k < n_reals; ++k) cur.real("a real tag");
    const int64_t n_ints = cur.integer("the number of integer tags");
    std::vector<int64_t> ints;
    for (int64_t k = 0; k < n_ints; ++k) ints.push_back(cur.integer("an integer tag"));
    if (ints.size() < 3) cur.fail("a data section needs 3 integer tags (time step, components, count)");
    h.step = ints[0], h.components = ints[1], h.count = ints[2];
    if (h.components < 1 || h.components > 64 || h.count < 0) cur.fail("bad data section tags");
    if (h.name.empty()) h.name = "data";
    cur.next_line();
    p = cur.p;
    return h;
}

void MshReader::store_data(const std::string& section, const DataHeader& h, const std::vector<int64_t>& tags,
                           const std::vector<double>& values, const char* where) {
    const bool nodes = section == "NodeData";
    std::string name = h.name;
    if (const int seen = view_names_[section + "\n" + h.name]++; seen > 0) name += " (" + std::to_string(seen + 1) + ")";
    const size_t comps = size_t(h.components);
    if (nodes) {
        Property& p = d_.properties.add(Entity::Vertex, name, DType::Float64, uint32_t(comps), d_.n_vertices());
        double* out = p.as<double>();
        std::fill(out, out + p.count() * comps, std::numeric_limits<double>::quiet_NaN());
        for (size_t k = 0; k < tags.size(); ++k) {
            const int32_t v = nodes_.find(tags[k]);
            if (v < 0) fail(where, "$NodeData '" + h.name + "' gives a value to node " + std::to_string(tags[k]) + ", which $Nodes does not list");
            std::copy_n(&values[k * comps], comps, out + size_t(v) * comps);
        }
        return;
    }
    std::unordered_map<int64_t, std::pair<bool, size_t>> index;  // element tag -> (is cell, index)
    for (size_t c = 0; c < cell_tags_.size(); ++c) index[cell_tags_[c]] = {true, c};
    for (size_t s = 0; s < surface_tags_.size(); ++s) index.emplace(surface_tags_[s], std::pair{false, s});
    Property* cells = nullptr;
    Property* surface = nullptr;
    for (size_t k = 0; k < tags.size(); ++k) {
        auto it = index.find(tags[k]);
        if (it == index.end()) continue;  // an element this reader dropped (points, lines)
        Property*& p = it->second.first ? cells : surface;
        if (!p) {
            p = &d_.properties.add(it->second.first ? Entity::Cell : Entity::SurfaceElement, name, DType::Float64,
                                   uint32_t(comps), it->second.first ? cell_tags_.size() : surface_tags_.size());
            std::fill(p->as<double>(), p->as<double>() + p->count() * comps, std::numeric_limits<double>::quiet_NaN());
        }
        std::copy_n(&values[k * comps], comps, p->as<double>() + it->second.second * comps);
    }
}

void MshReader::data_ascii(const std::string& section, const char* b, const char* e) {
    const char* p = b;
    const DataHeader h = data_header(p, e);
    const auto nums = parse_reals(path_, file_.data(), p, e);
    const size_t per = 1 + size_t(h.components);
    if (nums.size() != size_t(h.count) * per)
        fail(nums.size() < size_t(h.count) * per ? e : token_position(p, e, size_t(h.count) * per),
             "$" + section + " '" + h.name + "': the tags say " + std::to_string(h.count) + " rows of " + std::to_string(per) +
                 " numbers, the section holds " + std::to_string(nums.size()));
    std::vector<int64_t> tags(size_t(h.count));
    std::vector<double> values(size_t(h.count) * size_t(h.components));
    for (size_t k = 0; k < tags.size(); ++k) {
        const double tag = nums[k * per];
        // A cast of a tag that is not a whole number in range is undefined.
        if (tag != std::floor(tag) || std::abs(tag) > 9.0e15)
            fail(token_position(p, e, k * per), "$" + section + " '" + h.name + "': row " + std::to_string(k + 1) + "'s tag " +
                                                    std::to_string(tag) + " is not a whole number in range");
        tags[k] = int64_t(tag);
        std::copy_n(&nums[k * per + 1], size_t(h.components), &values[k * size_t(h.components)]);
    }
    store_data(section, h, tags, values, p);
}

}  // namespace msh

std::unique_ptr<DataObject> read_msh(const std::string& path, const FileOptions&) {
    VolumeData d;
    {
        const InputFile file(path);
        d = msh::MshReader(file, path).read();
    }
    return make_volume_object(std::move(d), path, msh::kPlugin);
}

}  // namespace of::io
