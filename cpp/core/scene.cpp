#include "openflipper/core/scene.h"

#include "openflipper/core/errors.h"
#include "openflipper/core/loaded_group.h"

namespace of {

Scene::Scene() {
    script_log_.set_listener([this](const std::string& line) { events_.publish(ScriptCommand{line}); });
}

Scene::~Scene() {
    for (auto& [_, obj] : objects_) {
        obj->deleted_ = true;
        obj->scene_ = nullptr;
    }
}

ObjectId Scene::add(std::unique_ptr<DataObject> obj, ObjectId parent) {
    return add_shared(std::shared_ptr<DataObject>(std::move(obj)), parent);
}

ObjectId Scene::add_shared(std::shared_ptr<DataObject> obj, ObjectId parent) {
    if (!obj) throw InvalidInput("Scene::add: null object");
    if (obj->scene_) throw InvalidInput("object '" + obj->name() + "' is already in a scene");
    if (obj->deleted_) throw ObjectDeletedError("object '" + obj->name() + "' was removed from its scene");
    ObjectId id;
    {
        std::lock_guard lock(mutex_);
        id = next_id_++;
        obj->id_ = id;
        obj->scene_ = this;
        obj->bump_versions(UpdateType::All);
        objects_.emplace(id, std::move(obj));
    }
    if (parent != kNoObject) set_parent(id, parent);
    events_.publish(ObjectAdded{id});
    return id;
}

void Scene::remove(ObjectId id) {
    std::vector<ObjectId> doomed;
    {
        std::lock_guard lock(mutex_);
        if (!objects_.count(id)) throw ObjectDeletedError("object " + std::to_string(id) + " is not in the scene");
        doomed.push_back(id);
        for (size_t i = 0; i < doomed.size(); ++i)
            for (auto& [cid, c] : objects_)
                if (c->parent_ == doomed[i]) doomed.push_back(cid);
        for (ObjectId d : doomed) {
            objects_[d]->deleted_ = true;
            objects_[d]->scene_ = nullptr;
            objects_.erase(d);
        }
    }
    for (ObjectId d : doomed) backups_.forget(d);
    for (ObjectId d : doomed) events_.publish(ObjectRemoved{d});
}

void Scene::clear() {
    for (ObjectId id : ids())
        if (contains(id)) remove(id);
}

bool Scene::contains(ObjectId id) const {
    std::lock_guard lock(mutex_);
    return objects_.count(id) != 0;
}

DataObject& Scene::object(ObjectId id) const { return *shared(id); }

std::shared_ptr<DataObject> Scene::shared(ObjectId id) const {
    std::lock_guard lock(mutex_);
    auto it = objects_.find(id);
    if (it == objects_.end()) {
        if (id >= 1 && id < next_id_) throw ObjectDeletedError("object " + std::to_string(id) + " was removed from the scene");
        throw InvalidInput("no object with id " + std::to_string(id) + " in the scene");
    }
    return it->second;
}

std::vector<ObjectId> Scene::ids() const {
    std::lock_guard lock(mutex_);
    std::vector<ObjectId> out;
    for (auto& [id, _] : objects_) out.push_back(id);
    return out;
}

std::vector<ObjectId> Scene::children(ObjectId group) const {
    std::lock_guard lock(mutex_);
    std::vector<ObjectId> out;
    for (auto& [id, o] : objects_)
        if (o->parent_ == group) out.push_back(id);
    return out;
}

void Scene::set_parent(ObjectId id, ObjectId group) {
    std::lock_guard lock(mutex_);
    DataObject& obj = object(id);
    if (group != kNoObject) {
        DataObject& g = object(group);
        if (g.type_name() != "Group") throw InvalidInput("object " + std::to_string(group) + " is a " + g.type_name() + ", not a Group");
        for (ObjectId p = group; p != kNoObject; p = object(p).parent_)
            if (p == id) throw InvalidInput("setting the parent of " + std::to_string(id) + " to " + std::to_string(group) + " would make a cycle");
    }
    obj.parent_ = group;
}

ObjectId Scene::load(const std::string& path, const FileOptions& opts) {
    // Read completely before adding, so a failed read leaves nothing behind.
    auto obj = FileFormatRegistry::instance().read(path, opts);
    std::vector<std::unique_ptr<DataObject>> members;
    if (auto* group = dynamic_cast<LoadedGroup*>(obj.get())) {
        members = std::move(group->members);
        obj = group->clone();  // a plain Group
    }
    ObjectId id = add(std::move(obj));
    for (auto& m : members) {
        if (m->source_path().empty()) m->set_source_path(object(id).source_path());
        add(std::move(m), id);
    }
    return id;
}

void Scene::save(ObjectId id, const std::string& path, const FileOptions& opts) const {
    FileFormatRegistry::instance().write(object(id), path, opts);
}

void Scene::updated(ObjectId id, UpdateType type) {
    object(id).bump_versions(type);
    events_.publish(ObjectUpdated{id, type});
}

static BoundingBox transformed(const BoundingBox& b, const std::array<double, 16>& m) {
    BoundingBox out;
    if (!b.valid) return out;
    for (int corner = 0; corner < 8; ++corner) {
        double p[3] = {corner & 1 ? b.max[0] : b.min[0], corner & 2 ? b.max[1] : b.min[1], corner & 4 ? b.max[2] : b.min[2]};
        double q[3];
        for (int r = 0; r < 3; ++r) q[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
        out.extend(q);
    }
    return out;
}

BoundingBox Scene::bounding_box() const {
    std::lock_guard lock(mutex_);
    BoundingBox b;
    for (auto& [_, o] : objects_)
        if (o->visible()) b.extend(transformed(o->bounding_box(), o->transform()));
    return b;
}

}  // namespace of
