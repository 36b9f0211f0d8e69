#include "openflipper/core/file_format_registry.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "openflipper/core/atomic_write.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_interfaces.h"

namespace of {

namespace fs = std::filesystem;

FileFormatRegistry& FileFormatRegistry::instance() {
    static FileFormatRegistry registry;
    return registry;
}

void FileFormatRegistry::add(FileFormat format) {
    note_registration("file format", format.name);
    formats_.push_back(std::move(format));
}

void FileFormatRegistry::remove_plugin(const std::string& plugin) {
    std::erase_if(formats_, [&](const FileFormat& f) { return f.plugin == plugin; });
}

std::vector<const FileFormat*> FileFormatRegistry::for_extension(const std::string& ext) const {
    std::vector<const FileFormat*> out;
    for (auto& f : formats_) {
        if (std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) out.push_back(&f);
    }
    return out;
}

std::vector<std::string> FileFormatRegistry::extensions() const {
    std::set<std::string> all;
    for (auto& f : formats_) all.insert(f.extensions.begin(), f.extensions.end());
    return {all.begin(), all.end()};
}

static std::string known_extensions_text(const FileFormatRegistry& r) {
    std::string s;
    for (auto& e : r.extensions()) s += (s.empty() ? "" : ", ") + e;
    return s.empty() ? "none (no file plug-in loaded)" : s;
}

// "obj (TriangleMesh, PolyMesh), ply (TriangleMesh, PolyMesh, PointCloud), ..."
static std::string writable_text(const FileFormatRegistry& r) {
    std::string s;
    for (auto& e : r.extensions()) {
        std::vector<std::string> types;
        for (const FileFormat* f : r.for_extension(e))
            if (f->write)
                for (auto& t : f->write_types)
                    if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);
        if (types.empty()) continue;
        std::string list;
        for (auto& t : types) list += (list.empty() ? "" : ", ") + t;
        s += (s.empty() ? "" : ", ") + e + " (" + list + ")";
    }
    return s.empty() ? "none (no file plug-in with a writer loaded)" : s;
}

static const char* special_file_kind(const fs::file_status& st) {
    switch (st.type()) {
        case fs::file_type::fifo: return "a FIFO";
        case fs::file_type::socket: return "a socket";
        case fs::file_type::character: return "a character device";
        case fs::file_type::block: return "a block device";
        default: return "of an unknown kind";
    }
}

std::unique_ptr<DataObject> FileFormatRegistry::read(const std::string& path, const FileOptions& opts) const {
    std::string ext = file_extension(path);
    auto formats = for_extension(ext);
    std::erase_if(formats, [](const FileFormat* f) { return !f->read; });
    if (formats.empty())
        throw FileFormatError(path, "", "no reader for extension '." + ext + "' (known: " + known_extensions_text(*this) + ")");
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) throw FileFormatError(path, "", "file does not exist");
    if (fs::is_directory(st)) throw FileFormatError(path, "", "is a directory, not a file");
    // Before any reader opens it: opening a FIFO waits for a writer, a device never ends.
    if (!fs::is_regular_file(st))
        throw FileFormatError(path, "", std::string("not a regular file (") + special_file_kind(st) + "); only files can be read");
    std::unique_ptr<DataObject> obj;
    try {
        obj = formats.front()->read(path, opts);
    } catch (const std::invalid_argument& e) {  // checks of the arrays a reader made (InvalidInput)
        throw FileFormatError(path, "", e.what());
    } catch (const std::out_of_range& e) {
        throw FileFormatError(path, "", e.what());
    } catch (const std::length_error& e) {  // a size taken from the file
        throw FileFormatError(path, "", e.what());
    }
    if (!obj) throw FileFormatError(path, "", "reader returned nothing");
    obj->set_source_path(fs::absolute(path).string());
    if (obj->name().empty()) obj->set_name(fs::path(path).filename().string());
    return obj;
}

void FileFormatRegistry::write(const DataObject& obj, const std::string& path, const FileOptions& opts) const {
    std::string ext = file_extension(path);
    const FileFormat* format = nullptr;
    for (auto* f : for_extension(ext)) {
        if (!f->write) continue;
        if (std::find(f->write_types.begin(), f->write_types.end(), obj.type_name()) != f->write_types.end()) {
            format = f;
            break;
        }
    }
    if (!format)
        throw InvalidInput("cannot write a " + obj.type_name() + " as '." + ext + "' (" + path +
                           "); writable extensions and the types each takes: " + writable_text(*this));
    write_atomically(path, [&](const std::string& tmp) { format->write(obj, tmp, opts); });
}

std::string file_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace of
