#include "openflipper/types/point_cloud.h"

#include <algorithm>

#include "openflipper/core/errors.h"

namespace of {

void PointCloudObject::resize(size_t n) {
    const size_t old = size();
    positions.resize(3 * n);
    if (n > old) std::fill(positions.begin() + 3 * old, positions.end(), 0.0);  // PointBuffer leaves them unset
    if (has_normals()) normals.resize(3 * n);
    if (has_colors()) colors.resize(4 * n);
    if (has_radii()) radii.resize(n);
    selection.resize(n);
}

BoundingBox PointCloudObject::bounding_box() const {
    BoundingBox b;
    for (size_t i = 0; i < size(); ++i) b.extend(&positions[3 * i]);
    return b;
}

std::unique_ptr<DataObject> PointCloudObject::clone() const {
    auto copy = std::make_unique<PointCloudObject>();
    copy_base_into(*copy);
    copy->positions = positions;
    copy->normals = normals;
    copy->colors = colors;
    copy->radii = radii;
    copy->selection = selection;
    return copy;
}

void PointCloudObject::assign_data(const DataObject& src) {
    const auto* other = as_point_cloud(&src);
    if (!other) throw InvalidInput("assign_data: cannot assign a " + src.type_name() + " to a PointCloud");
    if (other == this) return;
    positions = other->positions;
    normals = other->normals;
    colors = other->colors;
    radii = other->radii;
    selection = other->selection;
}

PointCloudObject* as_point_cloud(DataObject* obj) { return dynamic_cast<PointCloudObject*>(obj); }
const PointCloudObject* as_point_cloud(const DataObject* obj) { return dynamic_cast<const PointCloudObject*>(obj); }

}  // namespace of
