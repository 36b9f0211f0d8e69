#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <set>
#include <unordered_map>

#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_abaqus/abaqus_io.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_volume_common/number_block.h"
#include "openflipper/plugins/file_volume_common/volume_result.h"

namespace of::io {

using namespace volume;

namespace {

constexpr NumberSyntax kSyntax{true, false};
constexpr const char* kPlugin = "file_abaqus";

std::string upper(std::string s) {
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}
std::string trim(const std::string& s) {
    size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return s.substr(b, e - b);
}

struct ElementKind {
    int nodes = 0, dim = 0, corners = 0;
    CellType cell{};
};

// Abaqus element names: C3D<n>[suffix] solids, shells / membranes / plane
// elements <family><n>[suffix] (S4R, CPE4, M3D3, CAX8R, ...), beams and trusses.
bool element_kind(const std::string& name, ElementKind& k) {
    const auto digits_after = [&](size_t at) {
        size_t e = at;
        while (e < name.size() && std::isdigit(static_cast<unsigned char>(name[e]))) ++e;
        return e > at ? std::stoi(name.substr(at, e - at)) : 0;
    };
    if (name.rfind("C3D", 0) == 0) {
        k.nodes = digits_after(3), k.dim = 3;
        switch (k.nodes) {
            case 4: case 10: k.corners = 4, k.cell = CellType::Tetrahedron; return true;
            case 8: case 20: case 27: k.corners = 8, k.cell = CellType::Hexahedron; return true;
            case 6: case 15: k.corners = 6, k.cell = CellType::Wedge; return true;
            case 5: case 13: k.corners = 5, k.cell = CellType::Pyramid; return true;
            default: return false;
        }
    }
    for (const char* family : {"STRI", "CPS", "CPE", "CAX", "M3D", "R3D", "DC2D", "DS", "S"}) {
        const size_t n = std::strlen(family);
        if (name.rfind(family, 0) == 0 && name.size() > n && std::isdigit(static_cast<unsigned char>(name[n]))) {
            k.nodes = digits_after(n), k.dim = 2;
            if (std::string(family) == "STRI" && k.nodes == 65) k.nodes = 6;
            if (k.nodes == 3 || k.nodes == 6) k.corners = 3;
            else if (k.nodes == 4 || k.nodes == 8 || k.nodes == 9) k.corners = 4;
            else return false;
            return true;
        }
    }
    for (const char* family : {"B2", "B3", "T2D", "T3D", "SPRING", "CONN", "MASS", "ROTARYI"})
        if (name.rfind(family, 0) == 0) {
            k.dim = 1, k.nodes = std::max(1, digits_after(std::strlen(family)));
            return true;
        }
    return false;
}

class InpReader {
public:
    InpReader(const InputFile& file, const std::string& path) : path_(path), cur_{path, file.data(), file.data(), file.end(), kSyntax} {}

    VolumeData read() {
        while (cur_.p < cur_.end) {
            const char* line = cur_.p;
            const std::string text = cur_.rest_of_line();
            const std::string t = trim(text);
            if (t.empty() || t.rfind("**", 0) == 0) continue;
            if (t[0] != '*') cur_.fail_at(line, "data outside any keyword block: " + quote_token(line, cur_.end));
            keyword(t, line);
        }
        finish();
        return std::move(d_);
    }

private:
    // The number blocks after a keyword line, across comment lines, up to the next keyword.
    std::vector<std::pair<const char*, const char*>> data_blocks(const char* keyword) {
        std::vector<std::pair<const char*, const char*>> blocks;
        for (;;) {
            const char* b = cur_.p;
            const char* e = end_of_numbers(b, cur_.end, kSyntax);
            if (e > b) blocks.emplace_back(b, e);
            cur_.p = e;
            const char* q = e;
            while (q < cur_.end && (*q == ' ' || *q == '\t')) ++q;
            if (q + 1 < cur_.end && q[0] == '*' && q[1] == '*') {
                cur_.next_line();
                continue;
            }
            if (q < cur_.end && *q != '*' && *q != '\n' && *q != '\r')
                cur_.fail_at(q, std::string(keyword) + ": expected numbers, found " + quote_token(q, cur_.end));
            return blocks;
        }
    }
    // Every line up to the next keyword line (data of keywords that are not read).
    void skip_data() {
        while (cur_.p < cur_.end) {
            const char* q = cur_.p;
            while (q < cur_.end && (*q == ' ' || *q == '\t')) ++q;
            if (q < cur_.end && *q == '*' && !(q + 1 < cur_.end && q[1] == '*')) return;
            cur_.next_line();
        }
    }

    void keyword(const std::string& line, const char* at) {
        std::vector<std::string> parts;
        size_t s = 1;
        for (size_t i = 1; i <= line.size(); ++i)
            if (i == line.size() || line[i] == ',') parts.push_back(trim(line.substr(s, i - s))), s = i + 1;
        const std::string kw = upper(parts[0]);
        std::map<std::string, std::string> params;
        for (size_t i = 1; i < parts.size(); ++i) {
            const size_t eq = parts[i].find('=');
            params[upper(trim(parts[i].substr(0, eq)))] = eq == std::string::npos ? "" : trim(parts[i].substr(eq + 1));
        }
        if (kw == "NODE") {
            nodes(at);
        } else if (kw == "ELEMENT") {
            if (!params.count("TYPE")) cur_.fail_at(at, "*ELEMENT without TYPE=");
            elements(upper(params["TYPE"]), params.count("ELSET") ? params["ELSET"] : "", at);
        } else if (kw == "ELSET") {
            elset(params.count("ELSET") ? params["ELSET"] : "", params.count("GENERATE") > 0, at);
        } else {
            skipped_.insert("*" + kw);
            skip_data();
        }
    }

    void nodes(const char* at) {
        for (auto [b, e] : data_blocks("*NODE")) {
            const auto nums = parse_reals(path_, cur_.file_begin, b, e, kSyntax);
            size_t lines = 0;
            for (const char* q = b; q < e; q = static_cast<const char*>(std::memchr(q, '\n', size_t(e - q))) + 1) {
                const char* le = static_cast<const char*>(std::memchr(q, '\n', size_t(e - q)));
                bool content = false;
                for (const char* c = q; c < (le ? le : e); ++c) content |= !std::isspace(static_cast<unsigned char>(*c)) && *c != ',';
                lines += content;
                if (!le) break;
            }
            const size_t per = lines ? nums.size() / lines : 0;
            if (!lines || nums.size() != per * lines || (per != 3 && per != 4))
                fail_at_line(path_, cur_.file_begin, b, "*NODE: each line needs a node number and 2 or 3 coordinates");
            for (size_t i = 0; i < lines; ++i) {
                const double id = nums[i * per];
                if (id != double(int64_t(id)) || id < 0)
                    fail_at_line(path_, cur_.file_begin, token_position(b, e, i * per, kSyntax), "*NODE: bad node number");
                const int64_t tag = int64_t(id);
                if (!node_index_.emplace(tag, int32_t(node_ids_.size())).second)
                    fail_at_line(path_, cur_.file_begin, token_position(b, e, i * per, kSyntax), "*NODE: node " + std::to_string(tag) + " is defined twice");
                node_ids_.push_back(tag);
                d_.points.push_back(nums[i * per + 1]);
                d_.points.push_back(nums[i * per + 2]);
                d_.points.push_back(per == 4 ? nums[i * per + 3] : 0.0);
            }
        }
        (void)at;
    }

    void elements(const std::string& type, const std::string& set, const char* at) {
        ElementKind k;
        if (!element_kind(type, k)) cur_.fail_at(at, "*ELEMENT: the element type " + type + " is not read");
        const int32_t set_id = set.empty() ? 0 : set_index(set, k.dim);
        for (auto [b, e] : data_blocks("*ELEMENT")) {
            const auto nums = parse_integers(path_, cur_.file_begin, b, e, kSyntax);
            const size_t per = 1 + size_t(k.nodes);
            if (nums.size() % per)
                fail_at_line(path_, cur_.file_begin, token_position(b, e, nums.size() / per * per, kSyntax),
                             "*ELEMENT, TYPE=" + type + ": " + std::to_string(nums.size()) + " numbers do not make whole elements of " +
                                 std::to_string(per) + " (number and " + std::to_string(k.nodes) + " nodes)");
            for (size_t r = 0; r < nums.size() / per; ++r) {
                if (k.dim < 2) {
                    ++dropped_;
                    continue;
                }
                if (k.nodes != k.corners) higher_order_[type] += 1;
                int32_t v[8];
                for (int j = 0; j < k.corners; ++j) {
                    auto it = node_index_.find(nums[r * per + 1 + size_t(j)]);
                    if (it == node_index_.end())
                        fail_at_line(path_, cur_.file_begin, token_position(b, e, r * per + 1 + size_t(j), kSyntax),
                                     "element " + std::to_string(nums[r * per]) + " uses node " + std::to_string(nums[r * per + 1 + size_t(j)]) +
                                         ", which no *NODE defines");
                    v[j] = it->second;
                }
                const int64_t id = nums[r * per];
                if (k.dim == 3) {
                    CellBlock& blk = d_.block(k.cell);
                    blk.vertices.insert(blk.vertices.end(), v, v + k.corners);
                    cell_ids_.push_back(id), cell_sets_.push_back(set_id);
                    element_slot_[id] = {true, cell_ids_.size() - 1};
                } else {
                    d_.surface.vertices.insert(d_.surface.vertices.end(), v, v + k.corners);
                    d_.surface.offsets.push_back(int32_t(d_.surface.vertices.size()));
                    surface_ids_.push_back(id), surface_sets_.push_back(set_id);
                    element_slot_[id] = {false, surface_ids_.size() - 1};
                }
            }
        }
    }

    int32_t set_index(const std::string& name, int dim) {
        for (const auto& g : d_.groups)
            if (g.name == name) return g.id;
        d_.groups.push_back({dim, int(d_.groups.size()) + 1, name});
        return int32_t(d_.groups.size());
    }

    void elset(const std::string& name, bool generate, const char* at) {
        if (name.empty()) cur_.fail_at(at, "*ELSET without ELSET=");
        std::vector<int64_t> ids;
        if (end_of_numbers(cur_.p, cur_.end, kSyntax) == cur_.p) {  // lists other sets by name
            skipped_.insert("*ELSET " + name + " (lists set names)");
            skip_data();
            return;
        }
        for (auto [b, e] : data_blocks("*ELSET")) {
            NumberArray<int64_t> nums;
            try {
                nums = parse_integers(path_, cur_.file_begin, b, e, kSyntax);
            } catch (const FileFormatError&) {
                skipped_.insert("*ELSET " + name + " (lists set names)");
                skip_data();
                return;
            }
            if (generate) {
                if (nums.size() % 3) fail_at_line(path_, cur_.file_begin, b, "*ELSET, GENERATE: lines of first, last, step");
                for (size_t i = 0; i < nums.size(); i += 3) {
                    const int64_t first = nums[i], last = nums[i + 1];
                    const int64_t step = nums[i + 2] == 0 ? 1 : nums[i + 2];
                    if (step < 0) fail_at_line(path_, cur_.file_begin, b, "*ELSET, GENERATE: bad range");
                    if (last < first) continue;
                    // Unsigned: any int64 range fits, and no id steps past last.
                    const uint64_t count = (uint64_t(last) - uint64_t(first)) / uint64_t(step);
                    if (count > 100000000) fail_at_line(path_, cur_.file_begin, b, "*ELSET, GENERATE: bad range");
                    for (uint64_t k = 0; k <= count; ++k) ids.push_back(int64_t(uint64_t(first) + k * uint64_t(step)));
                }
            } else {
                ids.insert(ids.end(), nums.begin(), nums.end());
            }
        }
        pending_sets_.push_back({name, std::move(ids)});
    }

    void finish() {
        for (auto& [name, ids] : pending_sets_) {
            int dim = 3;
            for (int64_t id : ids)
                if (auto it = element_slot_.find(id); it != element_slot_.end()) {
                    dim = it->second.first ? 3 : 2;
                    break;
                }
            const int32_t set = set_index(name, dim);
            for (int64_t id : ids) {
                auto it = element_slot_.find(id);
                if (it == element_slot_.end()) continue;
                int32_t& slot = it->second.first ? cell_sets_[it->second.second] : surface_sets_[it->second.second];
                if (slot && slot != set) ++multi_set_;
                if (!slot) slot = set;
            }
        }
        const auto consecutive = [](const std::vector<int64_t>& ids, int64_t start) {
            for (size_t i = 0; i < ids.size(); ++i)
                if (ids[i] != start + int64_t(i) + 1) return false;
            return true;
        };
        const auto add_int = [&](Entity e, const char* name, const auto& values) {
            std::vector<int64_t> v(values.begin(), values.end());
            d_.properties.add(e, name, NdArray::copy_of(v.data(), {int64_t(v.size())}));
        };
        std::vector<int64_t> ordered(node_ids_.begin(), node_ids_.end());
        if (!consecutive(ordered, 0)) add_int(Entity::Vertex, "abaqus:node_id", ordered);
        if (!cell_ids_.empty() && !consecutive(cell_ids_, 0)) add_int(Entity::Cell, "abaqus:element_id", cell_ids_);
        if (!surface_ids_.empty() && !consecutive(surface_ids_, int64_t(cell_ids_.size())))
            add_int(Entity::SurfaceElement, "abaqus:element_id", surface_ids_);
        const auto any_set = [](const std::vector<int32_t>& s) { return std::any_of(s.begin(), s.end(), [](int32_t x) { return x != 0; }); };
        if (any_set(cell_sets_)) d_.properties.add(Entity::Cell, "abaqus:elset", NdArray::copy_of(cell_sets_.data(), {int64_t(cell_sets_.size())}));
        if (any_set(surface_sets_))
            d_.properties.add(Entity::SurfaceElement, "abaqus:elset", NdArray::copy_of(surface_sets_.data(), {int64_t(surface_sets_.size())}));
        for (auto& [type, n] : higher_order_)
            d_.warnings.push_back(std::to_string(n) + " second-order " + type + " elements read as their corners");
        if (dropped_) d_.warnings.push_back("dropped " + std::to_string(dropped_) + " beam, truss and point elements");
        if (multi_set_) d_.warnings.push_back(std::to_string(multi_set_) + " elements in several element sets keep the first");
        if (!skipped_.empty()) {
            std::string s = "skipped keywords";
            bool first = true;
            for (const auto& k : skipped_) s += (first ? " " : ", ") + k, first = false;
            d_.warnings.push_back(s);
        }
        if (d_.points.empty()) fail_file(path_, "no *NODE data");
    }

    const std::string& path_;
    TextCursor cur_;
    VolumeData d_;
    std::unordered_map<int64_t, int32_t> node_index_;
    std::vector<int64_t> node_ids_, cell_ids_, surface_ids_;
    std::vector<int32_t> cell_sets_, surface_sets_;
    std::unordered_map<int64_t, std::pair<bool, size_t>> element_slot_;
    std::vector<std::pair<std::string, std::vector<int64_t>>> pending_sets_;
    std::map<std::string, size_t> higher_order_;
    size_t dropped_ = 0, multi_set_ = 0;
    std::set<std::string> skipped_;
};

}  // namespace

std::unique_ptr<DataObject> read_inp(const std::string& path, const FileOptions&) {
    VolumeData d;
    {
        const InputFile file(path);
        d = InpReader(file, path).read();
    }
    return make_volume_object(std::move(d), path, kPlugin);
}

}  // namespace of::io
