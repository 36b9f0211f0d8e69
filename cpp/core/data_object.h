#pragma once
// DataObject: the base of everything a Scene holds. Type-specific data
// (meshes, point clouds...) lives in subclasses registered through the
// TypeRegistry; the core knows only this interface.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "openflipper/core/appearance.h"
#include "openflipper/core/update_type.h"

namespace of {

class Scene;
using ObjectId = int;
constexpr ObjectId kNoObject = -1;

// Part of an object's data saved for undo (see DataObject::save_part).
struct DataPart {
    virtual ~DataPart() = default;
    virtual size_t bytes() const = 0;
};

struct BoundingBox {
    std::array<double, 3> min{0, 0, 0};
    std::array<double, 3> max{0, 0, 0};
    bool valid = false;
    void extend(const double* p);
    void extend(const BoundingBox& b);
};

class DataObject {
public:
    explicit DataObject(std::string type_name);
    virtual ~DataObject() = default;
    DataObject(const DataObject&) = delete;
    DataObject& operator=(const DataObject&) = delete;

    ObjectId id() const { return id_; }
    const std::string& type_name() const { return type_name_; }  // as registered

    const std::string& name() const { return name_; }
    // Names are text: bytes that are not UTF-8 (a file name from another system) become U+FFFD.
    void set_name(std::string n);
    const std::string& source_path() const { return source_path_; }
    void set_source_path(std::string p) { source_path_ = std::move(p); }

    bool visible() const { return visible_; }
    void set_visible(bool v) { visible_ = v; }
    bool target() const { return target_; }
    void set_target(bool v) { target_ = v; }
    bool source() const { return source_; }
    void set_source(bool v) { source_ = v; }

    // Column-major 4x4 model transform (OpenGL convention), identity by default.
    const std::array<double, 16>& transform() const { return transform_; }
    void set_transform(const std::array<double, 16>& t) { transform_ = t; }

    ObjectId parent() const { return parent_; }  // a Group, or kNoObject

    const Appearance& appearance() const { return appearance_; }
    void set_appearance(Appearance a) { appearance_ = std::move(a); }

    // Object-space bounding box of the data (not transformed).
    virtual BoundingBox bounding_box() const { return {}; }
    // A deep copy of the data (used by undo and "new object from selection").
    virtual std::unique_ptr<DataObject> clone() const = 0;
    // Replaces this object's data by a copy of src's (same type; id, name,
    // scene and flags stay). Used by undo/redo so handles stay valid.
    // The default throws InvalidInput (type without undo support).
    virtual void assign_data(const DataObject& src);
    // Exchanges this object's data with other's (same type). Meshes swap
    // their storage, no copy; the default copies through clone/assign_data.
    virtual void swap_data(DataObject& other);
    // Approximate bytes held by the data (bounds the undo history).
    virtual size_t data_bytes() const { return sizeof(*this); }

    // Undo of a change that alters only some of the data (a smoother moves
    // points and normals, nothing else) keeps just that part, a fraction of
    // a clone(). save_part: a copy of what a change of kind `update` can
    // alter, or nullptr when the type keeps no such part (then clone()).
    virtual std::unique_ptr<DataPart> save_part(UpdateType) const { return nullptr; }
    // Copies that part from src (same type, same element counts) into this
    // object's own storage, so views of it stay valid; false, with nothing
    // changed, when src does not fit (then assign_data).
    virtual bool assign_part(const DataObject&, UpdateType) { return false; }
    // Exchanges a saved part with the current data in place (undo and redo
    // in one); throws InvalidInput, with nothing changed, if the element
    // counts no longer match.
    virtual void swap_part(DataPart&) {}

    // Monotonic counters bumped by Scene::updated(); caches compare them.
    uint64_t version(UpdateType t) const;
    void bump_versions(UpdateType t);

    bool deleted() const { return deleted_; }
    // The scene holding this object, or nullptr (built but not yet added, or removed).
    Scene* scene() const { return scene_; }

protected:
    void copy_base_into(DataObject& other) const;  // name, flags, transform, appearance

private:
    friend class Scene;
    ObjectId id_ = kNoObject;
    std::string type_name_;
    std::string name_;
    std::string source_path_;
    bool visible_ = true;
    bool target_ = true;
    bool source_ = false;
    std::array<double, 16> transform_{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    Appearance appearance_;
    ObjectId parent_ = kNoObject;
    std::array<uint64_t, 11> versions_{};  // one per UpdateType bit
    std::atomic<bool> deleted_{false};
    Scene* scene_ = nullptr;
};

// A Group holds no data of its own; children point at it through parent().
class GroupObject : public DataObject {
public:
    GroupObject() : DataObject("Group") {}
    std::unique_ptr<DataObject> clone() const override;
};

}  // namespace of
