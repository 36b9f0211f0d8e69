#pragma once
// Atomic file writes: the one place that writes a file through a temporary
// beside it and renames it over the target. Saving never harms another
// file: the temporary has a random name and is created O_EXCL | O_NOFOLLOW
// (a planted file or symlink of that name is never followed or reused), a
// symlinked target has its final file replaced (the link stays), the
// target's permission bits are kept, and concurrent writers of one target
// each rename a whole file (the last one wins).
#include <functional>
#include <string>

namespace of {

// Calls write(tmp) with the path of a fresh, empty temporary file in the
// target's folder, then renames it over target (after resolving symlinks).
// Throws InvalidInput for a path with NUL bytes, FileSystemError naming the
// target for operating-system errors (a directory, no permission, a full
// disk; the same for such errors a writer reports on the temporary path);
// the temporary is removed on every failure and the target is unchanged.
void write_atomically(const std::string& target, const std::function<void(const std::string& tmp)>& write);

// The file the user asked for when `path` is the temporary of a write in
// progress (for messages of writers); `path` itself otherwise.
std::string atomic_write_target(const std::string& path);

}  // namespace of
