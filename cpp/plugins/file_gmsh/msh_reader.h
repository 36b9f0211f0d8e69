#pragma once
// The Gmsh reader's state (private to plug-in file_gmsh): the section
// loop and the ASCII sections live in msh_reader.cpp, the binary sections
// in msh_binary.cpp. Both feed elements through add_element / add_block.
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "openflipper/plugins/file_common/mapped_file.h"
#include "openflipper/plugins/file_gmsh/msh_elements.h"
#include "openflipper/plugins/file_volume_common/volume_result.h"

namespace of::io::msh {

// Node tag -> vertex index.
class NodeIndex {
public:
    void add(int64_t tag, int32_t index);  // call reserve_dense first when tags are known to be compact
    void reserve_dense(int64_t max_tag) { dense_.assign(size_t(max_tag) + 1, -1); }
    int32_t find(int64_t tag) const {
        if (tag >= 0 && size_t(tag) < dense_.size()) return dense_[size_t(tag)];
        auto it = sparse_.find(tag);
        return it == sparse_.end() ? -1 : it->second;
    }
    bool dense_for(int64_t max_tag, size_t n) const { return max_tag >= 0 && size_t(max_tag) <= 4 * n + 1024; }

private:
    std::vector<int32_t> dense_;
    std::unordered_map<int64_t, int32_t> sparse_;
};

class MshReader {
public:
    MshReader(const MappedFile& file, const std::string& path) : file_(file), path_(path) {}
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
    void add_block(const ElementType& t, size_t n, const int64_t* records, size_t stride, int32_t physical,
                   int32_t geometrical, const char* where);
    int32_t physical_of(int dim, int entity);
    void note_type(const ElementType& t, size_t n);
    [[noreturn]] void fail(const char* at, const std::string& what) const;
    [[noreturn]] void fail_byte(const char* at, const std::string& what) const;

    const MappedFile& file_;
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

}  // namespace of::io::msh
