#include "openflipper/types/point_cloud.h"

namespace of {

void PointCloudObject::resize(size_t n) {
    positions.resize(3 * n);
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

PointCloudObject* as_point_cloud(DataObject* obj) { return dynamic_cast<PointCloudObject*>(obj); }
const PointCloudObject* as_point_cloud(const DataObject* obj) { return dynamic_cast<const PointCloudObject*>(obj); }

}  // namespace of
