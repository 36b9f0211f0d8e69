#pragma once
// PointCloud: positions with optional normals, colors and radii, stored as
// flat arrays (numpy views without copies).
//
// The arrays live in one storage block that numpy views keep alive
// (storage()), as a mesh's views keep its mesh: a change of the point count
// (resize, deleting points, the undo of that) gives the cloud a new block,
// so a view taken before keeps the old arrays (safe to read, no longer the
// cloud) and its writes reach neither the cloud nor its undo history. Undo
// and redo at the same point count copy in place: views stay valid.
#include <memory>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/types/point_buffer.h"

namespace of {

struct PointCloudArrays {
    PointBuffer positions;          // 3 per point (a file reader's buffer, moved in)
    std::vector<double> normals;    // empty or 3 per point
    std::vector<float> colors;      // empty or 4 (RGBA 0..1) per point
    std::vector<float> radii;       // empty or 1 per point
    std::vector<uint8_t> selection; // one byte per point (0/1)
};

class PointCloudObject : public DataObject {
public:
    static constexpr const char* kTypeName = "PointCloud";
    PointCloudObject() : DataObject(kTypeName) {}

    size_t size() const { return arrays_->positions.size() / 3; }
    // Resizes all present attributes (and the selection) to n points, into
    // a new storage block when n differs; new points are at the origin.
    void resize(size_t n);

    bool has_normals() const { return !arrays_->normals.empty(); }
    bool has_colors() const { return !arrays_->colors.empty(); }
    bool has_radii() const { return !arrays_->radii.empty(); }

    // The arrays; the references are valid until the point count changes.
    PointBuffer& positions() { return arrays_->positions; }
    const PointBuffer& positions() const { return arrays_->positions; }
    std::vector<double>& normals() { return arrays_->normals; }
    const std::vector<double>& normals() const { return arrays_->normals; }
    std::vector<float>& colors() { return arrays_->colors; }
    const std::vector<float>& colors() const { return arrays_->colors; }
    std::vector<float>& radii() { return arrays_->radii; }
    const std::vector<float>& radii() const { return arrays_->radii; }
    std::vector<uint8_t>& selection() { return arrays_->selection; }
    const std::vector<uint8_t>& selection() const { return arrays_->selection; }
    // The current storage block, for numpy views (watched_owner).
    std::shared_ptr<const void> storage() const { return arrays_; }

    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    // Copies src's arrays (a PointCloud): in place at the same point count
    // and attributes, else into a new block.
    void assign_data(const DataObject& src) override;
    // Exchanges the data with other's (a PointCloud): element by element at
    // the same point count and attributes, else the blocks; a block that
    // views still hold is not handed to other (the undo step) but copied.
    void swap_data(DataObject& other) override;
    size_t data_bytes() const override;

private:
    std::shared_ptr<PointCloudArrays> arrays_ = std::make_shared<PointCloudArrays>();
};

PointCloudObject* as_point_cloud(DataObject* obj);
const PointCloudObject* as_point_cloud(const DataObject* obj);

}  // namespace of
