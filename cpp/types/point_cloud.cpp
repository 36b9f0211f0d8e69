#include "openflipper/types/point_cloud.h"

#include <algorithm>

#include "openflipper/core/errors.h"

namespace of {

namespace {

bool same_shapes(const PointCloudArrays& a, const PointCloudArrays& b) {
    return a.positions.size() == b.positions.size() && a.normals.size() == b.normals.size() &&
           a.colors.size() == b.colors.size() && a.radii.size() == b.radii.size() && a.selection.size() == b.selection.size();
}

template <class V>
void swap_elements(V& a, V& b) {
    std::swap_ranges(a.begin(), a.end(), b.begin());
}

}  // namespace

void PointCloudObject::resize(size_t n) {
    const size_t old = size();
    if (n == old) return;
    auto fresh = std::make_shared<PointCloudArrays>(*arrays_);
    fresh->positions.resize(3 * n);
    if (n > old) std::fill(fresh->positions.begin() + 3 * old, fresh->positions.end(), 0.0);  // PointBuffer leaves them unset
    if (has_normals()) fresh->normals.resize(3 * n);
    if (has_colors()) fresh->colors.resize(4 * n);
    if (has_radii()) fresh->radii.resize(n);
    fresh->selection.resize(n);
    arrays_ = std::move(fresh);
}

BoundingBox PointCloudObject::bounding_box() const {
    BoundingBox b;
    for (size_t i = 0; i < size(); ++i) b.extend(&arrays_->positions[3 * i]);
    return b;
}

std::unique_ptr<DataObject> PointCloudObject::clone() const {
    auto copy = std::make_unique<PointCloudObject>();
    copy_base_into(*copy);
    *copy->arrays_ = *arrays_;
    return copy;
}

void PointCloudObject::assign_data(const DataObject& src) {
    const auto* other = as_point_cloud(&src);
    if (!other) throw InvalidInput("assign_data: cannot assign a " + src.type_name() + " to a PointCloud");
    if (other == this) return;
    if (same_shapes(*arrays_, *other->arrays_)) *arrays_ = *other->arrays_;  // vectors of equal size copy in place
    else arrays_ = std::make_shared<PointCloudArrays>(*other->arrays_);
}

void PointCloudObject::swap_data(DataObject& other_obj) {
    auto* other = as_point_cloud(&other_obj);
    if (!other) throw InvalidInput("swap_data: cannot swap a " + other_obj.type_name() + " with a PointCloud");
    if (other == this) return;
    PointCloudArrays& a = *arrays_;
    PointCloudArrays& b = *other->arrays_;
    if (same_shapes(a, b)) {  // in place: views of this cloud see the exchanged data
        swap_elements(a.positions, b.positions);
        swap_elements(a.normals, b.normals);
        swap_elements(a.colors, b.colors);
        swap_elements(a.radii, b.radii);
        swap_elements(a.selection, b.selection);
        return;
    }
    std::swap(arrays_, other->arrays_);
    // Storage still held elsewhere (numpy views taken before) stays with its
    // holders: other, the undo step, gets a copy, so writes through a stale
    // view reach neither this cloud nor its undo.
    if (other->arrays_.use_count() > 1) other->arrays_ = std::make_shared<PointCloudArrays>(*other->arrays_);
}

size_t PointCloudObject::data_bytes() const {
    const PointCloudArrays& a = *arrays_;
    return sizeof(*this) + a.positions.size() * sizeof(double) + a.normals.size() * sizeof(double) +
           (a.colors.size() + a.radii.size()) * sizeof(float) + a.selection.size();
}

PointCloudObject* as_point_cloud(DataObject* obj) { return dynamic_cast<PointCloudObject*>(obj); }
const PointCloudObject* as_point_cloud(const DataObject* obj) { return dynamic_cast<const PointCloudObject*>(obj); }

}  // namespace of
