#pragma once
// InputFile: a whole input file read into memory, the input of every fast
// reader. Read, not mapped: a mapped file truncated by another program
// while a reader walks it kills the process (SIGBUS); a file that changes
// while it is read is refused instead. Big buffers are recycled blocks
// (memory/recycled_blocks.h) read by several threads at once.
#include <cstddef>
#include <string>
#include <string_view>

namespace of::io {

class InputFile {
public:
    // Reads path. Throws FileFormatError when the file is missing, is not a
    // regular file (checked without waiting: a FIFO is never opened for
    // reading), cannot be read, is empty (unless allow_empty), or changed
    // size or modification time while it was read ("file changed while reading").
    explicit InputFile(const std::string& path, bool allow_empty = false);
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    const char* data() const { return data_; }
    const char* end() const { return data_ + size_; }
    size_t size() const { return size_; }
    std::string_view view() const { return {data_, size_}; }
    const std::string& path() const { return path_; }

private:
    // The bytes, freed however they were allocated (also when the constructor throws).
    struct Buffer {
        char* bytes = nullptr;
        size_t size = 0;
        bool recycled = false;  // a recycled block, else operator new
        Buffer() = default;
        Buffer(const Buffer&) = delete;
        Buffer& operator=(const Buffer&) = delete;
        ~Buffer();
    };
    std::string path_;
    Buffer buffer_;
    const char* data_ = "";
    size_t size_ = 0;
};

}  // namespace of::io
