#include "openflipper/core/data_object.h"

#include <algorithm>
#include <bit>

#include "openflipper/core/errors.h"
#include "openflipper/core/text.h"

namespace of {

void BoundingBox::extend(const double* p) {
    for (int i = 0; i < 3; ++i) {
        if (!valid || p[i] < min[i]) min[i] = p[i];
        if (!valid || p[i] > max[i]) max[i] = p[i];
    }
    valid = true;
}

void BoundingBox::extend(const BoundingBox& b) {
    if (!b.valid) return;
    extend(b.min.data());
    extend(b.max.data());
}

DataObject::DataObject(std::string type_name) : type_name_(std::move(type_name)) {}

void DataObject::set_name(std::string n) { name_ = is_utf8(n) ? std::move(n) : to_utf8(n); }

uint64_t DataObject::version(UpdateType t) const {
    uint64_t v = 0;
    for (size_t bit = 0; bit < versions_.size(); ++bit) {
        if (touches(t, UpdateType(1u << bit))) v = std::max(v, versions_[bit]);
    }
    return v;
}

void DataObject::bump_versions(UpdateType t) {
    // Topology invalidates everything that is stored per element.
    if (touches(t, UpdateType::Topology)) t = UpdateType::All;
    static std::atomic<uint64_t> counter{0};  // one clock for all, so versions never repeat
    uint64_t now = ++counter;
    for (size_t bit = 0; bit < versions_.size(); ++bit) {
        if (touches(t, UpdateType(1u << bit))) versions_[bit] = now;
    }
}

void DataObject::copy_base_into(DataObject& other) const {
    other.name_ = name_;
    other.source_path_ = source_path_;
    other.visible_ = visible_;
    other.target_ = target_;
    other.source_ = source_;
    other.transform_ = transform_;
    other.appearance_ = appearance_;
}

std::unique_ptr<DataObject> GroupObject::clone() const {
    auto g = std::make_unique<GroupObject>();
    copy_base_into(*g);
    return g;
}

void DataObject::assign_data(const DataObject&) {
    throw InvalidInput("objects of type " + type_name_ + " do not support undo");
}

void DataObject::swap_data(DataObject& other) {
    std::unique_ptr<DataObject> mine = clone();
    assign_data(other);
    other.assign_data(*mine);
}

}  // namespace of
