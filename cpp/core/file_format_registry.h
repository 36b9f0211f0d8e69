#pragma once
// FileFormatRegistry: file plug-ins register readers and writers per
// extension. Scene::load/save go through it.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/data_object.h"

namespace of {

// Options a caller may pass to a reader or writer.
struct FileOptions {
    bool force_triangles = false;  // load polygonal files as TriangleMesh (triangulated)
    bool binary = true;            // writers: binary where the format has both
    std::string prefer_type;       // "PointCloud" to read a PLY with faces as points, ...
};

struct FileFormat {
    std::string name;                     // "PLY"
    std::string plugin;                   // plug-in that registered it
    std::vector<std::string> extensions;  // lower case, without dot: {"ply"}
    std::vector<std::string> write_types; // type names the writer accepts
    // Reads a whole file; throws FileFormatError naming path, location and problem.
    std::function<std::unique_ptr<DataObject>(const std::string& path, const FileOptions&)> read;
    // Writes obj to path, a fresh temporary (the registry renames it over the target;
    // atomic_write_target(path) names the target); throws on failure.
    std::function<void(const DataObject& obj, const std::string& path, const FileOptions&)> write;
};

class FileFormatRegistry {
public:
    static FileFormatRegistry& instance();

    void add(FileFormat format);
    void remove_plugin(const std::string& plugin);
    // Formats for an extension ("ply"), in registration order.
    std::vector<const FileFormat*> for_extension(const std::string& ext) const;
    std::vector<std::string> extensions() const;

    // Reads path with the first reader of its extension. Throws FileFormatError
    // for unknown extensions, missing files and bad content.
    std::unique_ptr<DataObject> read(const std::string& path, const FileOptions& opts = {}) const;
    // Writes to a temporary file beside path and renames it over path, so a
    // failed write never destroys an existing file.
    void write(const DataObject& obj, const std::string& path, const FileOptions& opts = {}) const;

private:
    std::vector<FileFormat> formats_;
};

// Lower-case extension without the dot ("mesh.PLY" -> "ply").
std::string file_extension(const std::string& path);

}  // namespace of
