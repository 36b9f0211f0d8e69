#include <algorithm>
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_common/output_file.h"
#include "openflipper/plugins/file_xyz/xyz_io.h"
#include "openflipper/types/point_cloud.h"

namespace of::io {

namespace {

const PointCloudObject& cloud(const DataObject& obj, const char* format) {
    auto* pc = as_point_cloud(&obj);
    if (!pc) throw InvalidInput("cannot write a " + obj.type_name() + " as " + format + " (point clouds only)");
    return *pc;
}

void put_xyz(OutputFile& out, const PointCloudObject& pc, size_t i) {
    for (int k = 0; k < 3; ++k) {
        if (k) out.put(' ');
        out.put_real(pc.positions()[3 * i + size_t(k)]);
    }
}

void put_color(OutputFile& out, const PointCloudObject& pc, size_t i) {
    for (int k = 0; k < 3; ++k) {
        const float c = pc.colors()[4 * i + size_t(k)];
        out.put(' ');
        out.put_int(std::lround(std::clamp(std::isfinite(c) ? c : 0.0f, 0.0f, 1.0f) * 255.0f));
    }
}

}  // namespace

void write_xyz(const DataObject& obj, const std::string& path, const FileOptions&) {
    const PointCloudObject& pc = cloud(obj, "XYZ");
    OutputFile out(path);
    for (size_t i = 0; i < pc.size(); ++i) {
        put_xyz(out, pc, i);
        if (pc.has_normals()) {
            for (int k = 0; k < 3; ++k) {
                out.put(' ');
                out.put_real(pc.normals()[3 * i + size_t(k)]);
            }
        } else if (pc.has_colors()) {
            put_color(out, pc, i);
        }
        out.put('\n');
    }
    out.close();
}

void write_pts(const DataObject& obj, const std::string& path, const FileOptions&) {
    const PointCloudObject& pc = cloud(obj, "PTS");
    OutputFile out(path);
    out.put_int(int64_t(pc.size()));
    out.put('\n');
    for (size_t i = 0; i < pc.size(); ++i) {
        put_xyz(out, pc, i);
        if (pc.has_colors()) put_color(out, pc, i);
        out.put('\n');
    }
    out.close();
}

}  // namespace of::io
