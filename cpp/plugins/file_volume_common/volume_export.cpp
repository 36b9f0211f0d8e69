#include "openflipper/plugins/file_volume_common/volume_export.h"

#include "openflipper/core/atomic_write.h"
#include "openflipper/core/errors.h"

namespace of::io {

using namespace volume;

const VolumeMeshObject& volume_to_write(const DataObject& obj, const std::string& format) {
    const VolumeMeshObject* vm = as_volume_mesh(&obj);
    if (!vm) throw InvalidInput(format + " files hold volume meshes, not a " + obj.type_name());
    return *vm;
}

const CellVertices& element_cells(const VolumeMeshObject& vm, const std::string& format) {
    const CellVertices* cv = vm.cell_vertices();
    if (!cv)
        throw InvalidInput(format + " files hold tets, hexes, wedges and pyramids; this VolumeMesh has general polyhedra "
                                    "(write it as .ovm, .ovmb or .hedra)");
    return *cv;
}

std::string written_path(const std::string& path) { return atomic_write_target(path); }

double property_value(const Property& p, size_t i) {
    switch (p.dtype) {
        case DType::Bool:
        case DType::UInt8: return double(p.as<uint8_t>()[i]);
        case DType::Int32: return double(p.as<int32_t>()[i]);
        case DType::UInt32: return double(p.as<uint32_t>()[i]);
        case DType::Int64: return double(p.as<int64_t>()[i]);
        case DType::Float32: return double(p.as<float>()[i]);
        case DType::Float64: return p.as<double>()[i];
    }
    return 0;
}

std::optional<std::vector<int64_t>> integer_property(const VolumeMeshObject& vm, Entity e, const std::string& name) {
    const Property* p = vm.properties().find(e, name);
    if (!p || p->components != 1) return std::nullopt;
    std::vector<int64_t> out(p->count());
    for (size_t i = 0; i < out.size(); ++i) {
        if (p->dtype == DType::Int64)
            out[i] = p->as<int64_t>()[i];
        else
            out[i] = int64_t(property_value(*p, i));
    }
    return out;
}

}  // namespace of::io
