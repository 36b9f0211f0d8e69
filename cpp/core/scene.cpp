#include "openflipper/core/scene.h"

#include "openflipper/core/data_lock.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/finite_positions.h"
#include "openflipper/core/loaded_group.h"
#include "openflipper/core/object_properties.h"
#include "openflipper/core/recorder_touch.h"
#include "openflipper/core/type_registry.h"

namespace of {

void register_core_types() {
    static std::once_flag once;
    std::call_once(once, [] {
        if (TypeRegistry::instance().has("Group")) return;
        TypeInfo t;
        t.name = "Group";
        t.description = "a named group of objects";
        t.hooks.create = [] { return std::make_unique<GroupObject>(); };
        t.hooks.encode = [](const DataObject&) { return EncodedObject{"Group", {}, {}}; };
        t.hooks.decode = [](const EncodedObject& e) -> std::unique_ptr<DataObject> {
            if (!e.arrays.empty()) throw InvalidInput("a Group holds no arrays, the log gives '" + e.arrays.begin()->first + "'");
            return std::make_unique<GroupObject>();
        };
        TypeRegistry::instance().add(std::move(t));
    });
}

namespace {

TypeHooks hooks_of(const DataObject& obj) {
    if (!TypeRegistry::instance().has(obj.type_name())) return {};
    return TypeRegistry::instance().get(obj.type_name()).hooks;
}

// The properties an added object has that a new one does not.
Args added_properties(const DataObject& o) {
    static const std::array<double, 16> identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    Args p{{"name", o.name()}};
    if (!o.visible()) p["visible"] = false;
    if (!o.target()) p["target"] = false;
    if (o.source()) p["source"] = true;
    if (o.appearance().base_color) p["base_color"] = get_object_property(o, "base_color");
    if (o.appearance().opacity != 1.0f) p["opacity"] = get_object_property(o, "opacity");
    if (o.appearance().line_color) p["line_color"] = get_object_property(o, "line_color");
    if (o.appearance().line_width != 1.0f) p["line_width"] = get_object_property(o, "line_width");
    if (o.transform() != identity) p["transform"] = get_object_property(o, "transform");
    if (o.appearance().texture) p["texture"] = get_object_property(o, "texture");
    const Appearance& look = o.appearance();
    if (look.point_size) p["point_size"] = get_object_property(o, "point_size");
    if (look.depth_test) p["depth_test"] = *look.depth_test;
    if (look.backface_culling) p["backface_culling"] = *look.backface_culling;
    if (look.show_bounding_box) p["show_bounding_box"] = true;
    if (look.show_coordsys) p["show_coordsys"] = true;
    return p;
}

Command command(std::string op, Args params) {
    Command c;
    c.op = std::move(op);
    c.params = std::move(params);
    return c;
}

}  // namespace

Scene::Scene() { register_core_types(); }

Scene::~Scene() { detach_all(); }

void Scene::detach_all() {
    std::lock_guard lock(mutex_);
    for (auto& [_, obj] : objects_) {
        forget_data_lock(*obj);
        obj->deleted_ = true;
        obj->scene_ = nullptr;
    }
}

ObjectId Scene::add(std::unique_ptr<DataObject> obj, ObjectId parent) {
    return add_shared(std::shared_ptr<DataObject>(std::move(obj)), parent);
}

void Scene::check_group(ObjectId id, ObjectId group) const {
    if (group == kNoObject) return;
    DataObject& g = object(group);
    if (g.type_name() != "Group") throw InvalidInput("object " + std::to_string(group) + " is a " + g.type_name() + ", not a Group");
    for (ObjectId p = group; p != kNoObject; p = object(p).parent_)
        if (p == id) throw InvalidInput("setting the parent of " + std::to_string(id) + " to " + std::to_string(group) + " would make a cycle");
}

ObjectId Scene::add_shared(std::shared_ptr<DataObject> obj, ObjectId parent) {
    if (!obj) throw InvalidInput("Scene::add: null object");
    if (obj->scene_) throw InvalidInput("object '" + obj->name() + "' is already in a scene");
    if (obj->deleted_) throw ObjectDeletedError("object '" + obj->name() + "' was removed from its scene");
    Recorder::Scope scope(recorder_);
    Command c = command("add", {});
    if (scope.outermost()) {  // nested adds are part of the outer command: no copy of the data
        // A type without an encode hook is added all the same; its replay says the data is missing.
        if (TypeHooks hooks = hooks_of(*obj); hooks.encode) c.object = hooks.encode(*obj);
        c.params = added_properties(*obj);
    }
    ObjectId id;
    {
        std::lock_guard lock(mutex_);
        check_group(kNoObject, parent);  // before anything changes: a bad parent adds nothing
        id = next_id_++;
        obj->id_ = id;
        obj->scene_ = this;
        obj->parent_ = parent;
        obj->bump_versions(UpdateType::All);
        objects_.emplace(id, std::move(obj));
    }
    recorder_.note_created(id);
    c.params["parent"] = parent == kNoObject ? Value{} : Value{ObjectRef{parent}};
    events_.publish(ObjectAdded{id});
    scope.record(std::move(c));
    return id;
}

void Scene::remove(ObjectId id) {
    Recorder::Scope scope(recorder_);
    std::vector<ObjectId> doomed;
    {
        std::lock_guard lock(mutex_);
        if (!objects_.count(id)) throw ObjectDeletedError("object " + std::to_string(id) + " is not in the scene");
        doomed.push_back(id);
        for (size_t i = 0; i < doomed.size(); ++i)
            for (auto& [cid, c] : objects_)
                if (c->parent_ == doomed[i]) doomed.push_back(cid);
        for (ObjectId d : doomed) {
            auto it = objects_.find(d);
            forget_data_lock(*it->second);
            it->second->deleted_ = true;
            it->second->scene_ = nullptr;
            objects_.erase(it);
        }
    }
    for (ObjectId d : doomed) backups_.forget(d);
    for (ObjectId d : doomed) events_.publish(ObjectRemoved{d});
    scope.record(command("remove", {{"object", ObjectRef{id}}}));
}

void Scene::clear() {
    Recorder::Scope scope(recorder_);
    for (ObjectId id : ids())
        if (contains(id)) remove(id);
    scope.record(command("clear", {}));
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
    Recorder::Scope scope(recorder_);
    {
        std::lock_guard lock(mutex_);
        DataObject& obj = object(id);
        check_group(id, group);
        obj.parent_ = group;
    }
    updated(id, UpdateType::Parent);
    scope.record(command("set_parent", {{"object", ObjectRef{id}}, {"group", group == kNoObject ? Value{} : Value{ObjectRef{group}}}}));
}

ObjectId Scene::load(const std::string& path, const FileOptions& opts) {
    Recorder::Scope scope(recorder_);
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
    scope.record(command("load", {{"path", path}, {"force_triangles", opts.force_triangles}, {"as_type", opts.prefer_type}}));
    return id;
}

void Scene::save(ObjectId id, const std::string& path, const FileOptions& opts) const {
    FileFormatRegistry::instance().write(object(id), path, opts);
}

void Scene::set_property(ObjectId id, const std::string& name, const Value& value) {
    Recorder::Scope scope(recorder_);
    DataObject& obj = object(id);
    Value v = canonical_property(name, value);
    UpdateType t = set_object_property(obj, name, v);
    updated(id, t);
    scope.record(command("set", {{"object", ObjectRef{id}}, {"property", name}, {"value", std::move(v)}}));
}

void Scene::set_array(ObjectId id, const std::string& name, const NdArray& value, const std::string& op) {
    if (op != "set_array" && op != "write") throw InvalidInput("set_array: op must be 'set_array' or 'write', got '" + op + "'");
    Recorder::Scope scope(recorder_);
    DataObject& obj = object(id);
    TypeHooks hooks = hooks_of(obj);
    if (!hooks.assign_array) throw InvalidInput("objects of type " + obj.type_name() + " have no arrays that can be set");
    auto slot_of = [&](std::vector<int64_t>* shape) {
        UpdateType t = UpdateType::Geometry;
        if (hooks.arrays)
            for (auto& s : hooks.arrays(obj))
                if (s.name == name) {
                    t = s.update;
                    if (shape) *shape = s.shape;
                }
        return t;
    };
    if (name == kPositionsArray && value.dtype == DType::Float64 && value.shape.size() == 2 && value.shape[1] == 3) {
        const std::string problem = positions_problem(value.values<double>().data(), size_t(value.shape[0]));
        if (!problem.empty())
            throw InvalidInput("set_array '" + name + "' of " + obj.type_name() + " " + std::to_string(id) + ": " + problem +
                               "; positions must be finite (nothing was changed)");
    }
    std::vector<int64_t> before, after;
    slot_of(&before);
    hooks.assign_array(obj, name, value);
    UpdateType t = slot_of(&after);
    if (!before.empty() && before != after) t = t | UpdateType::Topology;  // a new row count (types that allow one)
    updated(id, t);
    scope.record(command(op, {{"object", ObjectRef{id}}, {"name", name}, {"value", value}}));
}

void Scene::announce(ObjectId id, UpdateType what) {
    // Checked before the scope records what was written through views: a refused update records nothing.
    if (touches(what, UpdateType::Geometry)) {
        const DataObject& obj = object(id);
        const std::string problem = nonfinite_positions_of(obj);
        if (!problem.empty())
            throw InvalidInput("update(GEOMETRY) of " + obj.type_name() + " " + std::to_string(id) + " ('" + obj.name() +
                               "') refused: " + problem + "; positions must be finite: fix them in its points and "
                               "call update() again");
    }
    Recorder::Scope scope(recorder_);  // first records what was written through views
    DataObject& obj = object(id);
    TypeHooks hooks = hooks_of(obj);
    if (hooks.derive) hooks.derive(obj, what);
    updated(id, what);
    scope.record(command("update", {{"object", ObjectRef{id}}, {"what", int64_t(uint32_t(what))}}));
}

void Scene::undo(ObjectId id) {
    Recorder::Scope scope(recorder_);
    backups_.undo(object(id));
    scope.record(command("undo", {{"object", ObjectRef{id}}}));
}

void Scene::redo(ObjectId id) {
    Recorder::Scope scope(recorder_);
    backups_.redo(object(id));
    scope.record(command("redo", {{"object", ObjectRef{id}}}));
}

void Scene::backup(ObjectId id, const std::string& description) {
    Recorder::Scope scope(recorder_);
    backups_.snapshot(object(id), description);
    scope.record(command("backup", {{"object", ObjectRef{id}}, {"description", description}}));
}

void Scene::updated(ObjectId id, UpdateType type) {
    note_touched_here(recorder_, id);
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

static std::array<double, 16> multiplied(const std::array<double, 16>& a, const std::array<double, 16>& b) {
    std::array<double, 16> r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row)
            for (int k = 0; k < 4; ++k) r[size_t(c * 4 + row)] += a[size_t(k * 4 + row)] * b[size_t(c * 4 + k)];
    return r;
}

std::array<double, 16> Scene::world_transform(ObjectId id) const {
    std::lock_guard lock(mutex_);
    const DataObject* o = &object(id);
    std::array<double, 16> m = o->transform();
    for (ObjectId p = o->parent_; p != kNoObject; p = o->parent_) {  // set_parent refuses cycles
        o = &object(p);
        m = multiplied(o->transform(), m);
    }
    return m;
}

bool Scene::shown(ObjectId id) const {
    std::lock_guard lock(mutex_);
    for (ObjectId p = id; p != kNoObject; p = object(p).parent_)
        if (!object(p).visible()) return false;
    return true;
}

BoundingBox Scene::bounding_box() const {
    std::lock_guard lock(mutex_);
    BoundingBox b;
    for (auto& [id, o] : objects_)
        if (shown(id)) b.extend(transformed(o->bounding_box(), world_transform(id)));
    return b;
}

std::array<double, 16> world_transform(const DataObject& obj) {
    Scene* scene = obj.scene();
    return scene && !obj.deleted() ? scene->world_transform(obj.id()) : obj.transform();
}

}  // namespace of
