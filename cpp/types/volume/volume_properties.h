#pragma once
// Named per-entity arrays of a volume mesh ("properties", as
// OpenVolumeMesh calls them): scalars or short vectors of numbers on the
// vertices, edges, half-edges, faces, half-faces, cells, the surface
// elements a file lists, or the mesh as a whole. File readers fill them
// from what the format carries (OpenVolumeMesh properties, Medit and Gmsh
// references, VTK point and cell data); writers write back what their
// format can hold. Python sees each as a writable numpy view
// (vm.properties.cells["medit:ref"]).
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/array.h"

namespace of::volume {

enum class Entity : uint8_t { Vertex, Edge, HalfEdge, Face, HalfFace, Cell, Mesh, SurfaceElement };
constexpr int kEntityCount = 8;

const char* entity_plural(Entity e);  // "vertices", "edges", ..., "mesh", "surface_elements"
Entity parse_entity(const std::string& plural);  // inverse; throws InvalidInput listing the choices

struct Property {
    std::string name;
    Entity entity = Entity::Vertex;
    DType dtype = DType::Float64;
    uint32_t components = 1;  // 1: a scalar per entity; 2..: a vector
    // Shared so that numpy views keep the storage alive after a remove.
    std::shared_ptr<std::vector<std::byte>> bytes = std::make_shared<std::vector<std::byte>>();
    std::string file_type;  // the type name the file gave it ("float", "vec3d"), reused when written back

    size_t count() const;  // entities covered
    std::byte* data() { return bytes->data(); }
    const std::byte* data() const { return bytes->data(); }
    template <class T>
    T* as() { return reinterpret_cast<T*>(bytes->data()); }
    template <class T>
    const T* as() const { return reinterpret_cast<const T*>(bytes->data()); }
    // The property as an NdArray: shape (count,) or (count, components).
    NdArray to_array() const;
};

class PropertyStore {
public:
    // Adds (or replaces) a zero-filled property for n entities.
    Property& add(Entity e, const std::string& name, DType dtype, uint32_t components, size_t n);
    // Adds (or replaces) a property holding a copy of the array (1-D or 2-D).
    Property& add(Entity e, const std::string& name, const NdArray& values);
    Property* find(Entity e, const std::string& name);
    const Property* find(Entity e, const std::string& name) const;
    bool remove(Entity e, const std::string& name);
    std::vector<std::string> names(Entity e) const;  // in the order they were added
    const std::vector<Property>& of(Entity e) const { return props_[size_t(e)]; }
    std::vector<Property>& of(Entity e) { return props_[size_t(e)]; }
    // Drops the properties of edges, half-edges, faces and half-faces (their numbering changed).
    void drop_topology_properties();
    bool empty() const;
    size_t bytes() const;
    // A deep copy (views of this store keep seeing this store's arrays).
    PropertyStore copy() const;
    bool operator==(const PropertyStore& o) const;

private:
    std::vector<Property> props_[kEntityCount];
};

}  // namespace of::volume
