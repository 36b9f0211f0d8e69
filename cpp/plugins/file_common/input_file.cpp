#include "openflipper/plugins/file_common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <new>

#include "openflipper/core/errors.h"
#include "openflipper/memory/recycled_blocks.h"
#include "openflipper/types/parallel_chunks.h"

namespace of::io {

namespace {

struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

constexpr size_t kReadChunk = size_t(8) << 20;  // bytes one thread reads at a time

bool same_file_state(const struct stat& a, const struct stat& b) {
    return a.st_size == b.st_size && a.st_mtim.tv_sec == b.st_mtim.tv_sec && a.st_mtim.tv_nsec == b.st_mtim.tv_nsec &&
           a.st_ino == b.st_ino;
}

// Reads [offset, offset + n) into out; the bytes read (fewer: the file ended), or -1 with errno.
ssize_t read_range(int fd, char* out, size_t n, size_t offset) {
    size_t done = 0;
    while (done < n) {
        const ssize_t r = ::pread(fd, out + done, n - done, off_t(offset + done));
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) return -1;
        if (r == 0) break;
        done += size_t(r);
    }
    return ssize_t(done);
}

}  // namespace

InputFile::InputFile(const std::string& path, bool allow_empty) : path_(path) {
    // O_NONBLOCK: a FIFO put in the file's place opens at once (and is refused below).
    Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
    if (f.fd < 0) throw FileFormatError(path, "", std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(f.fd, &st) != 0) throw FileFormatError(path, "", std::string("cannot stat: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) throw FileFormatError(path, "", "not a regular file");
    size_ = size_t(st.st_size);
    if (size_ == 0) {
        if (!allow_empty) throw FileFormatError(path, "byte 0", "empty file");
        return;
    }
    const bool recycled = memory::recycled_blocks::kEnabled && size_ >= memory::recycled_blocks::kMinBytes;
    buffer_.bytes = static_cast<char*>(recycled ? memory::recycled_blocks::take(size_) : ::operator new(size_));
    buffer_.size = size_;
    buffer_.recycled = recycled;
    char* out = buffer_.bytes;
    data_ = out;
    std::atomic<bool> failed{false}, short_read{false};
    std::atomic<int> error{0};
    const size_t chunks = (size_ + kReadChunk - 1) / kReadChunk;
    detail::parallel_chunks(chunks, 1, 1, [&](size_t, size_t b, size_t e) {
        const size_t from = b * kReadChunk, to = std::min(size_, e * kReadChunk);
        const ssize_t r = read_range(f.fd, out + from, to - from, from);
        if (r < 0) error = errno, failed = true;
        else if (size_t(r) < to - from) short_read = true;
    });
    if (failed) throw FileFormatError(path, "", std::string("cannot read: ") + std::strerror(error.load()));
    struct stat after {};
    if (short_read || ::fstat(f.fd, &after) != 0 || !same_file_state(st, after))
        throw FileFormatError(path, "", "file changed while reading (" + std::to_string(size_) + " bytes when opened, " +
                                            std::to_string(after.st_size) + " now): read it again once it is complete");
}

InputFile::~InputFile() = default;

InputFile::Buffer::~Buffer() {
    if (!bytes) return;
    if (recycled) memory::recycled_blocks::give_back(bytes, size);
    else ::operator delete(bytes);
}

}  // namespace of::io
