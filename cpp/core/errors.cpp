#include "openflipper/core/errors.h"

#include "openflipper/core/text.h"

namespace of {

static std::string format_file_error(const std::string& path, const std::string& where,
                                     const std::string& what) {
    std::string msg = path;
    if (!where.empty()) msg += ":" + where;
    return printable_text(msg + ": " + what);  // readers quote the file's bytes
}

FileFormatError::FileFormatError(const std::string& path, const std::string& where,
                                 const std::string& what)
    : std::runtime_error(format_file_error(path, where, what)), path_(path) {}

}  // namespace of
