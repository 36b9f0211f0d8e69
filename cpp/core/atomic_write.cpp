#include "openflipper/core/atomic_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>

#include "openflipper/core/errors.h"
#include "openflipper/core/file_system_error.h"
#include "openflipper/core/text.h"

namespace of {

namespace fs = std::filesystem;

namespace {

// Temporaries of the writes in progress -> their targets (for atomic_write_target).
std::mutex temps_mutex;
std::map<std::string, std::string> temps;

// The file a chain of symlinks ends at (it may not exist yet: a dangling
// link is written through, as a shell's `>` does).
std::string resolve_links(const std::string& target) {
    std::string p = target;
    for (int depth = 0; depth < 40; ++depth) {  // Linux's own limit
        struct stat st;
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        std::error_code ec;
        const fs::path link = fs::read_symlink(p, ec);
        if (ec) throw FileSystemError(target, ec.value(), "cannot read the symlink");
        p = link.is_absolute() ? link.string() : (fs::path(p).parent_path() / link).string();
    }
    throw FileSystemError(target, ELOOP, "cannot follow its symlinks");
}

// A short random name, so any name the target may have (up to NAME_MAX) works.
std::string random_temp_name() {
    static thread_local std::mt19937_64 random{std::random_device{}()};
    char name[32];
    std::snprintf(name, sizeof name, ".of-%016llx.tmp", static_cast<unsigned long long>(random()));
    return name;
}

struct Temporary {
    std::string path;
    int fd = -1;
};

// Creates the temporary beside `file`, never opening an existing name.
Temporary create_temporary(const std::string& target, const std::string& file) {
    fs::path folder = fs::path(file).parent_path();
    if (folder.empty()) folder = ".";
    for (int attempt = 0; attempt < 100; ++attempt) {
        Temporary t{(folder / random_temp_name()).string()};
        // 0666 less the umask: the mode a new file of the user gets.
        t.fd = ::open(t.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (t.fd >= 0) return t;
        if (errno != EEXIST) throw FileSystemError(target, errno, "cannot create a file in its folder");
    }
    throw FileSystemError(target, EEXIST, "cannot create a temporary file in its folder");
}

// e, thrown by a writer on the temporary, as an error of the target:
// FileFormatError's message is "path[:where]: what".
FileFormatError on_target(const FileFormatError& e, const std::string& tmp, const std::string& target) {
    const std::string msg = e.what(), prefix = printable_text(tmp);
    if (msg.compare(0, prefix.size(), prefix) != 0) return FileFormatError(target, "", msg);
    const std::string rest = msg.substr(prefix.size());
    const size_t colon = rest.find(": ");
    if (colon == std::string::npos) return FileFormatError(target, "", rest);
    return FileFormatError(target, rest.substr(colon == 0 ? 0 : 1, colon == 0 ? 0 : colon - 1), rest.substr(colon + 2));
}

bool same_file(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

}  // namespace

void write_atomically(const std::string& target, const std::function<void(const std::string& tmp)>& write) {
    if (target.find('\0') != std::string::npos) throw InvalidInput("a path must not contain NUL characters");
    if (target.empty()) throw InvalidInput("the path is empty");
    const std::string file = resolve_links(target);
    struct stat old {};
    const bool exists = ::stat(file.c_str(), &old) == 0;
    if ((exists && S_ISDIR(old.st_mode)) || target.back() == '/') throw FileSystemError(target, EISDIR, "cannot save over a directory");
    // The rename needs only the folder's permission; a file its user may not write is not replaced either.
    if (exists && ::access(file.c_str(), W_OK) != 0) throw FileSystemError(target, errno, "cannot replace a file that is not writable");

    Temporary tmp = create_temporary(target, file);
    {
        std::lock_guard lock(temps_mutex);
        temps[tmp.path] = target;
    }
    auto finish = [&] {
        if (tmp.fd >= 0) ::close(tmp.fd);
        tmp.fd = -1;
        std::lock_guard lock(temps_mutex);
        temps.erase(tmp.path);
    };
    try {
        if (exists && S_ISREG(old.st_mode) && ::fchmod(tmp.fd, old.st_mode & 07777) != 0)
            throw FileSystemError(target, errno, "cannot keep the file's permissions");
        try {
            write(tmp.path);
        } catch (const FileSystemError& e) {  // writers name the path they were given
            if (e.path() != tmp.path) throw;
            throw FileSystemError(target, e.code(), e.action());
        } catch (const FileFormatError& e) {
            if (e.path() != tmp.path) throw;
            throw on_target(e, tmp.path, target);
        }
        // The name must still be the file created above: renaming something
        // put in its place would publish another file's content.
        struct stat created {}, named {};
        if (::fstat(tmp.fd, &created) != 0 || ::lstat(tmp.path.c_str(), &named) != 0 || !same_file(created, named))
            throw FileSystemError(target, EEXIST, "the temporary file was replaced while writing");
        if (::rename(tmp.path.c_str(), file.c_str()) != 0) throw FileSystemError(target, errno, "cannot replace the file");
    } catch (...) {
        ::unlink(tmp.path.c_str());
        finish();
        throw;
    }
    finish();
}

std::string atomic_write_target(const std::string& path) {
    std::lock_guard lock(temps_mutex);
    auto it = temps.find(path);
    return it == temps.end() ? path : it->second;
}

}  // namespace of
