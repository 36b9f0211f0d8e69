#include "openflipper/plugins/file_common/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_system_error.h"

namespace of::io {

OutputFile::OutputFile(const std::string& path) : path_(path), buf_(size_t(1) << 20) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw FileSystemError(path, errno, "cannot create the file");
}

OutputFile::~OutputFile() {
    if (fd_ >= 0) ::close(fd_);
}

void OutputFile::flush(size_t need) {
    size_t done = 0;
    while (done < used_) {
        ssize_t n = ::write(fd_, buf_.data() + done, used_ - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw FileSystemError(path_, n < 0 ? errno : EIO, "cannot write the file");
        done += size_t(n);
    }
    used_ = 0;
    if (need > buf_.size()) buf_.resize(need);
}

void OutputFile::put_real(double v) {
    reserve(32);
    auto r = std::to_chars(buf_.data() + used_, buf_.data() + used_ + 32, v);
    used_ = size_t(r.ptr - buf_.data());
}

void OutputFile::put_real(float v) {
    reserve(32);
    auto r = std::to_chars(buf_.data() + used_, buf_.data() + used_ + 32, v);
    used_ = size_t(r.ptr - buf_.data());
}

void OutputFile::put_int(int64_t v) {
    reserve(24);
    auto r = std::to_chars(buf_.data() + used_, buf_.data() + used_ + 24, v);
    used_ = size_t(r.ptr - buf_.data());
}

void OutputFile::close() {
    flush();
    int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw FileSystemError(path_, errno, "cannot close the file");
}

}  // namespace of::io
