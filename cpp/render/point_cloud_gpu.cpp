#include "openflipper/render/point_cloud_gpu.h"

#include "openflipper/core/errors.h"
#include "openflipper/types/point_cloud.h"

namespace of {

namespace {

class PointCloudGpu final : public GpuGeometryBuilder {
public:
    void update(const DataObject& obj, GpuBuild& b) const override {
        const PointCloudObject* pc = as_point_cloud(&obj);
        if (!pc) throw InvalidInput("point-cloud GPU geometry cannot draw a " + obj.type_name());
        if (b.geometry_changed) {
            std::vector<float> pos(pc->positions().begin(), pc->positions().end());
            b.upload(b.geometry.positions, pos);
            b.geometry.n_vertices = uint32_t(pc->size());
            if (pc->has_normals()) {
                std::vector<float> nrm(pc->normals().begin(), pc->normals().end());
                b.upload(b.geometry.normals, nrm);
            } else if (b.geometry.normals.valid()) {  // a valid normals buffer says the cloud has normals
                b.backend.destroy_buffer(b.geometry.normals);
                b.geometry.normals = {};
            }
        }
        if (b.color) {
            b.geometry.has_vertex_colors = pc->has_colors();
            std::vector<uint32_t> vc;
            const float* c = pc->colors().data();
            for (size_t i = 0; pc->has_colors() && i < pc->size(); ++i)
                vc.push_back(pack_rgba8(c[4 * i], c[4 * i + 1], c[4 * i + 2], c[4 * i + 3]));
            b.upload(b.geometry.colors, vc);
        }
    }
};

}  // namespace

std::shared_ptr<const GpuGeometryBuilder> point_cloud_gpu() { return std::make_shared<PointCloudGpu>(); }

}  // namespace of
