#pragma once
// PointCloud: positions with optional normals, colors and radii, stored as
// flat arrays (numpy views without copies).
#include <memory>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/types/point_buffer.h"

namespace of {

class PointCloudObject : public DataObject {
public:
    static constexpr const char* kTypeName = "PointCloud";
    PointCloudObject() : DataObject(kTypeName) {}

    size_t size() const { return positions.size() / 3; }
    // Resizes all present attributes (and the selection) to n points; new
    // points are at the origin.
    void resize(size_t n);

    bool has_normals() const { return !normals.empty(); }
    bool has_colors() const { return !colors.empty(); }
    bool has_radii() const { return !radii.empty(); }

    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    // Copies src's arrays (a PointCloud) into this cloud's own vectors, so
    // undo and redo work (a vector keeps its capacity: restoring a deletion
    // does not move the storage numpy views read).
    void assign_data(const DataObject& src) override;

    PointBuffer positions;          // 3 per point (a file reader's buffer, moved in)
    std::vector<double> normals;    // empty or 3 per point
    std::vector<float> colors;      // empty or 4 (RGBA 0..1) per point
    std::vector<float> radii;       // empty or 1 per point
    std::vector<uint8_t> selection; // one byte per point (0/1)
};

PointCloudObject* as_point_cloud(DataObject* obj);
const PointCloudObject* as_point_cloud(const DataObject* obj);

}  // namespace of
