#pragma once
// MappedFile: a whole input file mapped read-only into memory (mmap), the
// input of every fast reader. Small files are mapped too; the map is
// released by the destructor.
#include <cstddef>
#include <string>
#include <string_view>

namespace of::io {

class MappedFile {
public:
    // Maps path. Throws FileFormatError when the file is missing, is not a
    // regular file, cannot be read, or is empty (unless allow_empty).
    explicit MappedFile(const std::string& path, bool allow_empty = false);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const char* data() const { return data_; }
    const char* end() const { return data_ + size_; }
    size_t size() const { return size_; }
    std::string_view view() const { return {data_, size_}; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    const char* data_ = nullptr;
    size_t size_ = 0;
    bool mapped_ = false;
};

}  // namespace of::io
