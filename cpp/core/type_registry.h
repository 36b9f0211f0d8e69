#pragma once
// TypeRegistry: data types (TriangleMesh, PolyMesh, PointCloud, later
// B-splines, skeletons, volume meshes) register here by name; the core
// never hard-codes them.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/data_object.h"

namespace of {

struct TypeInfo {
    std::string name;                                        // "TriangleMesh"
    std::string description;                                 // one line
    std::function<std::unique_ptr<DataObject>()> create;     // an empty object
};

class TypeRegistry {
public:
    static TypeRegistry& instance();

    // Registers a type; registering the same name twice throws PluginError.
    void add(TypeInfo info);
    bool has(const std::string& name) const;
    const TypeInfo& get(const std::string& name) const;  // throws InvalidInput
    std::vector<std::string> names() const;

private:
    std::map<std::string, TypeInfo> types_;
};

}  // namespace of
