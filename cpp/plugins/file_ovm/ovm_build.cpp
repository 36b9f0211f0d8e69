#include "openflipper/plugins/file_ovm/ovm_build.h"

#include <cstring>

#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_volume_common/volume_result.h"

namespace of::io::ovm {

using namespace volume;

namespace {

void fill(Property& dst, const Parsed::Prop& src) {
    const size_t n = src.reals.empty() ? src.integers.size() : src.reals.size();
    for (size_t i = 0; i < n; ++i) {
        switch (dst.dtype) {
            case DType::Bool:
            case DType::UInt8: dst.as<uint8_t>()[i] = uint8_t(src.integers[i]); break;
            case DType::Int32: dst.as<int32_t>()[i] = int32_t(src.integers[i]); break;
            case DType::UInt32: dst.as<uint32_t>()[i] = uint32_t(src.integers[i]); break;
            case DType::Int64: dst.as<int64_t>()[i] = src.integers[i]; break;
            case DType::Float32: dst.as<float>()[i] = float(src.reals[i]); break;
            case DType::Float64: dst.as<double>()[i] = src.reals[i]; break;
        }
    }
}

}  // namespace

std::unique_ptr<DataObject> build(Parsed&& p, const std::string& path, const char* file_begin) {
    const size_t nv = p.points.size() / 3;
    auto edges = std::make_shared<Edges>();
    edges->edges = std::move(p.edges);
    edges->face_halfedges = std::move(p.face_halfedges);
    std::shared_ptr<const Faces> faces;
    std::unique_ptr<VolumeMeshObject> vm;
    try {
        faces = std::make_shared<const Faces>(
            faces_from_halfedges(*edges, p.face_offsets, std::move(p.cell_offsets), std::move(p.cell_halffaces), nv));
        vm = make_volume_mesh(std::move(p.points), faces, std::move(edges));
    } catch (const InvalidInput& e) {
        fail_file(path, e.what());
    }
    std::vector<std::string> warnings;
    for (const Parsed::Prop& src : p.props) {
        const size_t count = vm->entity_count(src.entity);
        const size_t values = src.reals.empty() ? src.integers.size() : src.reals.size();
        const std::string what = std::string(ascii_prefix(src.entity)) + " \"" + src.name + "\"";
        if (values != count * src.type.components) {
            const std::string msg = what + " has " + std::to_string(values) + " values for " + std::to_string(count) + " " +
                                    entity_plural(src.entity) + (src.type.components > 1 ? " of " + std::to_string(src.type.components) + " components" : "");
            if (src.at) fail_at_line(path, file_begin, src.at, msg);
            fail_file(path, msg);
        }
        if (src.type.dtype == DType::Bool)
            for (int64_t x : src.integers)
                if (x != 0 && x != 1) {
                    if (src.at) fail_at_line(path, file_begin, src.at, what + ": a bool property holds " + std::to_string(x));
                    fail_file(path, what + ": a bool property holds " + std::to_string(x));
                }
        Property& dst = vm->properties().add(src.entity, src.name, src.type.dtype, src.type.components, count);
        dst.file_type = src.file_type;
        fill(dst, src);
    }
    if (!p.skipped.empty()) {
        std::string s = "skipped properties of types that are not read:";
        for (size_t i = 0; i < p.skipped.size(); ++i) s += (i ? ", " : " ") + p.skipped[i];
        warnings.push_back(s);
    }
    log_warnings(warnings, path, "file_ovm");
    return vm;
}

}  // namespace of::io::ovm
