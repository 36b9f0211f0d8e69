#include "openflipper/types/volume/volume_properties.h"

#include <algorithm>
#include <cstring>

#include "openflipper/core/errors.h"

namespace of::volume {

namespace {
constexpr const char* kPlural[kEntityCount] = {"vertices", "edges", "halfedges", "faces", "halffaces", "cells", "mesh",
                                               "surface_elements"};
}

const char* entity_plural(Entity e) { return kPlural[size_t(e)]; }

Entity parse_entity(const std::string& plural) {
    for (int i = 0; i < kEntityCount; ++i)
        if (plural == kPlural[i]) return Entity(i);
    std::string list;
    for (auto* p : kPlural) list += (list.empty() ? "" : ", ") + std::string(p);
    throw InvalidInput("unknown entity '" + plural + "' (one of: " + list + ")");
}

size_t Property::count() const {
    const size_t per = dtype_size(dtype) * components;
    return per ? bytes->size() / per : 0;
}

NdArray Property::to_array() const {
    std::vector<int64_t> shape{int64_t(count())};
    if (components != 1) shape.push_back(int64_t(components));
    return NdArray::from_bytes(dtype, std::move(shape), *bytes);
}

Property& PropertyStore::add(Entity e, const std::string& name, DType dtype, uint32_t components, size_t n) {
    if (name.empty()) throw InvalidInput("a property needs a name");
    if (components == 0) throw InvalidInput("property '" + name + "' needs at least one component");
    Property p;
    p.name = name;
    p.entity = e;
    p.dtype = dtype;
    p.components = components;
    p.bytes->assign(n * components * dtype_size(dtype), std::byte{0});
    auto& list = props_[size_t(e)];
    for (auto& q : list)
        if (q.name == name) return q = std::move(p);
    return list.emplace_back(std::move(p));
}

Property& PropertyStore::add(Entity e, const std::string& name, const NdArray& values) {
    if (values.shape.empty() || values.shape.size() > 2)
        throw InvalidInput("property '" + name + "' must be a 1-D or 2-D array, got " + values.describe());
    const uint32_t comps = values.shape.size() == 2 ? uint32_t(values.shape[1]) : 1;
    Property& p = add(e, name, values.dtype, comps, size_t(values.shape[0]));
    if (values.nbytes()) std::memcpy(p.data(), values.data(), values.nbytes());
    return p;
}

Property* PropertyStore::find(Entity e, const std::string& name) {
    for (auto& p : props_[size_t(e)])
        if (p.name == name) return &p;
    return nullptr;
}

const Property* PropertyStore::find(Entity e, const std::string& name) const {
    return const_cast<PropertyStore*>(this)->find(e, name);
}

bool PropertyStore::remove(Entity e, const std::string& name) {
    auto& list = props_[size_t(e)];
    auto it = std::find_if(list.begin(), list.end(), [&](const Property& p) { return p.name == name; });
    if (it == list.end()) return false;
    list.erase(it);
    return true;
}

std::vector<std::string> PropertyStore::names(Entity e) const {
    std::vector<std::string> out;
    for (auto& p : props_[size_t(e)]) out.push_back(p.name);
    return out;
}

void PropertyStore::drop_topology_properties() {
    for (Entity e : {Entity::Edge, Entity::HalfEdge, Entity::Face, Entity::HalfFace}) props_[size_t(e)].clear();
}

bool PropertyStore::empty() const {
    for (auto& l : props_)
        if (!l.empty()) return false;
    return true;
}

size_t PropertyStore::bytes() const {
    size_t n = 0;
    for (auto& l : props_)
        for (auto& p : l) n += p.bytes->size();
    return n;
}

PropertyStore PropertyStore::copy() const {
    PropertyStore out;
    for (int i = 0; i < kEntityCount; ++i)
        for (const Property& p : props_[i]) {
            Property q = p;
            q.bytes = std::make_shared<std::vector<std::byte>>(*p.bytes);
            out.props_[i].push_back(std::move(q));
        }
    return out;
}

bool PropertyStore::operator==(const PropertyStore& o) const {
    for (int i = 0; i < kEntityCount; ++i) {
        if (props_[i].size() != o.props_[i].size()) return false;
        for (size_t k = 0; k < props_[i].size(); ++k) {
            const Property &a = props_[i][k], &b = o.props_[i][k];
            if (a.name != b.name || a.dtype != b.dtype || a.components != b.components || *a.bytes != *b.bytes) return false;
        }
    }
    return true;
}

}  // namespace of::volume
