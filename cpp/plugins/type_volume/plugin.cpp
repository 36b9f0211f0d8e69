// type_volume: registers the volume mesh types VolumeMesh (polyhedral),
// TetrahedralMesh and HexahedralMesh with their hooks (create, info,
// encode/decode, writable arrays, draw modes, scene-graph node, GPU
// geometry, selector). Interfaces: Type. Batch: yes.
#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/types/volume/volume_encode.h"
#include "openflipper/types/volume/volume_info.h"
#include "volume_render.h"
#include "volume_selector.h"

namespace {

using namespace of;

VolumeMeshObject& volume_of(DataObject& o) {
    auto* vm = as_volume_mesh(&o);
    if (!vm) throw InvalidInput("not a volume mesh: a " + o.type_name());
    return *vm;
}

TypeInfo volume_type(const char* name, const char* description) {
    TypeInfo t;
    t.name = name;
    t.description = description;
    const std::string type = name;
    t.hooks.create = [type] { return std::unique_ptr<DataObject>(volume::create_volume_mesh(type)); };
    t.hooks.info = [](const DataObject& o) {
        return volume::volume_info_dict(volume::compute_volume_info(volume_of(const_cast<DataObject&>(o))));
    };
    t.hooks.encode = [](const DataObject& o) { return volume::encode_volume_mesh(volume_of(const_cast<DataObject&>(o))); };
    t.hooks.decode = [](const EncodedObject& e) { return volume::decode_volume_mesh(e); };
    t.hooks.arrays = [](DataObject& o) { return volume::volume_array_slots(volume_of(o)); };
    t.hooks.assign_array = [](DataObject& o, const std::string& n, const NdArray& a) { volume::assign_volume_array(volume_of(o), n, a); };
    volume::cells_shrunk_mode();  // registers the type's own draw modes before they are named
    volume::cells_colored_mode();
    t.hooks.draw_modes = {"flat", "smooth", "wireframe", "hidden_line", "points", "cells_shrunk", "cells_colored"};
    t.hooks.node = volume::volume_node_factory();
    t.hooks.gpu = volume::volume_gpu();
    t.hooks.selector = volume::volume_selector();
    return t;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Volume meshes: polyhedral, tetrahedral and hexahedral cell complexes";
    ctx.info().interfaces = {"Type"};
    ctx.add_type(volume_type(VolumeMeshObject::kTypeName, "polyhedral volume mesh: cells bounded by polygonal faces"));
    ctx.add_type(volume_type(TetrahedralMeshObject::kTypeName, "tetrahedral volume mesh"));
    ctx.add_type(volume_type(HexahedralMeshObject::kTypeName, "hexahedral volume mesh"));
}

}  // namespace

OF_PLUGIN(init)
