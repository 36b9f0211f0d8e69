#pragma once
// The Gmsh reader's state (private to plug-in file_gmsh): the section
// loop and the ASCII sections live in msh_reader.cpp, the binary sections
// in msh_binary.cpp. Both feed elements through add_element / add_block.
#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_gmsh/msh_elements.h"
#include "openflipper/plugins/file_volume_common/volume_result.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::io::msh {

// Node tag -> vertex index: tag - first when the tags run first, first + 1,
// ... (the common case), else a table or a map.
class NodeIndex {
public:
    void add(int64_t tag, int32_t index);  // call reserve_dense first when tags are known to be compact
    void reserve_dense(int64_t max_tag) { dense_.assign(size_t(max_tag) + 1, -1); }
    int32_t find(int64_t tag) const {
        if (run_) return tag >= first_ && tag - first_ < run_ ? int32_t(tag - first_) : -1;
        if (tag >= 0 && size_t(tag) < dense_.size()) return dense_[size_t(tag)];
        auto it = sparse_.find(tag);
        return it == sparse_.end() ? -1 : it->second;
    }
    bool dense_for(int64_t max_tag, size_t n) const { return max_tag >= 0 && size_t(max_tag) <= 4 * n + 1024; }
    // Switches to tag - first when the n tags added run consecutively.
    void compact(size_t n);

private:
    std::vector<int32_t> dense_;
    std::unordered_map<int64_t, int32_t> sparse_;
    int64_t first_ = 0, run_ = 0;
};

class MshReader {
public:
    MshReader(const InputFile& file, const std::string& path) : file_(file), path_(path) {}
    VolumeData read();

private:
    // Sections.
    const char* read_format(const char* body);
    void physical_names(const char* b, const char* e);
    void entities_ascii(const char* b, const char* e);
    void nodes_ascii(const char* b, const char* e);
    void elements_ascii(const char* b, const char* e);
    void data_ascii(const std::string& section, const char* b, const char* e);
    const char* entities_binary(const char* b);
    const char* nodes_binary(const char* b);
    const char* elements_binary(const char* b);
    const char* data_binary(const std::string& section, const char* b);
    // The tag lines of a $NodeData / $ElementData header; p moves past them.
    struct DataHeader {
        std::string name;
        int64_t step = 0, components = 1, count = 0;
    };
    DataHeader data_header(const char*& p, const char* e);
    void store_data(const std::string& section, const DataHeader& h, const std::vector<int64_t>& tags,
                    const std::vector<double>& values, const char* where);

    // Elements: one at a time (2.2) or a block of one type and entity (4.1).
    void add_element(const ElementType& t, const int64_t* node_tags, int32_t physical, int32_t geometrical,
                     int64_t element_tag, const char* where);
    // A block of n elements, element e's tag at tags[e * stride] and its nodes after it.
    // A block of n elements, tag_at(e, 0) element e's tag and tag_at(e, 1 + k) its node k.
    template <class TagAt>
    void add_block(const ElementType& t, size_t n, TagAt&& tag_at, int32_t physical, int32_t geometrical, const char* where);
    int32_t physical_of(int dim, int entity);
    void note_type(const ElementType& t, size_t n);
    [[noreturn]] void fail(const char* at, const std::string& what) const;
    [[noreturn]] void fail_byte(const char* at, const std::string& what) const;

    const InputFile& file_;
    const std::string& path_;
    std::string version_;
    bool binary_ = false, big_endian_ = false, have_nodes_ = false;
    NodeIndex nodes_;
    std::map<std::pair<int, int>, std::vector<int32_t>> entity_physicals_;
    VolumeData d_;
    std::vector<int32_t> cell_physical_, cell_geometrical_, surface_physical_, surface_geometrical_;
    std::vector<int64_t> cell_tags_, surface_tags_;
    std::map<int, size_t> dropped_by_dim_, higher_order_by_code_;
    size_t multi_physical_entities_ = 0;
    std::vector<std::string> skipped_;
    std::map<std::string, int> view_names_;
};

template <class TagAt>
void MshReader::add_block(const ElementType& t, size_t n, TagAt&& tag_at, int32_t physical, int32_t geometrical,
                          const char* where) {
    note_type(t, n);
    if (t.dim < 2 || n == 0) return;
    const size_t k_max = size_t(t.corners);
    volume::IndexArray local;
    volume::IndexArray* out = &local;
    size_t at = 0;
    if (t.dim == 3) {
        out = &d_.block(t.cell).vertices;
        at = out->size();
    }
    out->resize(at + n * k_max);
    std::atomic<size_t> bad{n};
    volume::detail::parallel_for_each(n, [&](size_t e) {
        for (size_t k = 0; k < k_max; ++k) {
            const int32_t i = nodes_.find(tag_at(e, 1 + k));
            if (i < 0) {
                size_t cur = bad.load();
                while (e < cur && !bad.compare_exchange_weak(cur, e)) {
                }
            }
            (*out)[at + e * k_max + k] = i;
        }
    });
    if (const size_t e = bad.load(); e < n)
        for (size_t k = 0; k < k_max; ++k)
            if (nodes_.find(tag_at(e, 1 + k)) < 0)
                fail(where, "element " + std::to_string(tag_at(e, 0)) + " uses node " + std::to_string(tag_at(e, 1 + k)) +
                                ", which $Nodes does not list");
    auto& phys = t.dim == 3 ? cell_physical_ : surface_physical_;
    auto& geom = t.dim == 3 ? cell_geometrical_ : surface_geometrical_;
    auto& tags = t.dim == 3 ? cell_tags_ : surface_tags_;
    phys.insert(phys.end(), n, physical);
    geom.insert(geom.end(), n, geometrical);
    const size_t first_tag = tags.size();
    tags.resize(first_tag + n);
    volume::detail::parallel_for_each(n, [&](size_t e) { tags[first_tag + e] = tag_at(e, 0); });
    if (t.dim == 2)
        for (size_t e = 0; e < n; ++e) {
            d_.surface.vertices.insert(d_.surface.vertices.end(), local.begin() + std::ptrdiff_t(e * k_max),
                                       local.begin() + std::ptrdiff_t((e + 1) * k_max));
            d_.surface.offsets.push_back(int32_t(d_.surface.vertices.size()));
        }
}

}  // namespace of::io::msh
