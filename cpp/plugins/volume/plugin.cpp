// volume: operations on volume meshes, through the function registry (so
// every call is logged, and changes are undoable): the boundary surface as
// a new mesh, a cut plane, coloring cells by quality or by a property, and
// quality statistics. Interfaces: Algorithm. Batch: yes.
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/volume/cell_geometry.h"
#include "openflipper/types/volume/volume_boundary.h"
#include "openflipper/types/volume/volume_view.h"

namespace {

using namespace of;
using namespace of::volume;

VolumeMeshObject& volume_arg(FunctionCall& c, const std::string& fn) {
    DataObject& o = c.get_object("obj");
    auto* vm = as_volume_mesh(&o);
    if (!vm) throw InvalidInput(fn + ": 'obj' must be a volume mesh (VolumeMesh, TetrahedralMesh, HexahedralMesh), got a " + o.type_name());
    return *vm;
}

// (point, normal) from a (2, 3) or (6,) array.
CutPlane plane_arg(FunctionCall& c, const std::string& fn) {
    const NdArray& a = std::get<NdArray>(c.args.at("plane"));
    if (a.size() != 6 || (a.shape.size() != 1 && !(a.shape.size() == 2 && a.shape[0] == 2 && a.shape[1] == 3)))
        throw InvalidInput(fn + ": plane must be (point, normal): ((px, py, pz), (nx, ny, nz)) or 6 numbers, got an array " + a.describe());
    std::vector<double> v(6);
    for (size_t i = 0; i < 6; ++i) {
        switch (a.dtype) {
            case DType::Float64: v[i] = a.values<double>()[i]; break;
            case DType::Float32: v[i] = double(a.values<float>()[i]); break;
            case DType::Int64: v[i] = double(a.values<int64_t>()[i]); break;
            case DType::Int32: v[i] = double(a.values<int32_t>()[i]); break;
            default: throw InvalidInput(fn + ": plane must hold numbers, got " + a.describe());
        }
    }
    return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
}

Value boundary(FunctionCall& c) {
    const VolumeMeshObject& vm = volume_arg(c, "volume.boundary");
    std::unique_ptr<DataObject> surface = boundary_mesh(vm, c.get_bool("triangulate"));
    return ObjectRef{c.scene.add(std::move(surface))};
}

Value cut(FunctionCall& c) {
    VolumeMeshObject& vm = volume_arg(c, "volume.cut");
    std::optional<CutPlane> plane;
    if (c.has("plane")) plane = plane_arg(c, "volume.cut");
    c.scene.backups().apply(vm, "volume.cut", UpdateType::Visibility, [&](DataObject& work) {
        static_cast<VolumeMeshObject&>(work).set_cut_plane(plane ? &*plane : nullptr);
    });
    size_t counts[3] = {0, 0, 0};
    for (CutSide s : classify_cells(vm)) ++counts[int(s)];
    ValueDict out;
    out["kept"] = int64_t(counts[0]);
    out["cut"] = int64_t(counts[1]);
    out["removed"] = int64_t(counts[2]);
    return out;
}

Quality measure_arg(FunctionCall& c, const VolumeMeshObject& vm) {
    const std::string m = c.get_string("measure");
    return m == "auto" ? default_quality(vm) : parse_quality(m);
}

void range_args(FunctionCall& c, double& lo, double& hi) {
    lo = 1, hi = 0;  // lo > hi: the values' own range
    if (c.has("min") && c.has("max")) {
        lo = c.get_double("min"), hi = c.get_double("max");
        if (!(lo < hi)) throw InvalidInput("the color range needs min < max");
    } else if (c.has("min") || c.has("max")) {
        throw InvalidInput("give both min and max for the color range, or neither");
    }
}

Value color_by_quality(FunctionCall& c) {
    VolumeMeshObject& vm = volume_arg(c, "volume.color_by_quality");
    const Quality q = measure_arg(c, vm);
    const std::vector<double> values = cell_quality(vm, q);
    double lo, hi;
    range_args(c, lo, hi);
    c.scene.backups().apply(vm, "volume.color_by_quality", UpdateType::Color, [&](DataObject& work) {
        color_cells(static_cast<VolumeMeshObject&>(work), values, std::string("quality:") + quality_name(q), lo, hi);
    });
    return ObjectRef{vm.id()};
}

Value color_by_property(FunctionCall& c) {
    VolumeMeshObject& vm = volume_arg(c, "volume.color_by_property");
    const std::string name = c.get_string("property");
    const Property* p = vm.properties().find(Entity::Cell, name);
    if (!p) {
        std::string known;
        for (const auto& n : vm.properties().names(Entity::Cell)) known += (known.empty() ? "" : ", ") + n;
        throw InvalidInput("volume.color_by_property: no cell property '" + name + "' (cell properties: " + (known.empty() ? "none" : known) + ")");
    }
    const int64_t comp = c.get_int("component");
    if (comp < 0 || comp >= int64_t(p->components))
        throw InvalidInput("volume.color_by_property: '" + name + "' has " + std::to_string(p->components) + " components, not " + std::to_string(comp + 1));
    std::vector<double> values(p->count());
    const NdArray a = p->to_array();
    for (size_t i = 0; i < values.size(); ++i) {
        const size_t j = i * p->components + size_t(comp);
        switch (a.dtype) {
            case DType::Bool:
            case DType::UInt8: values[i] = double(a.values<uint8_t>()[j]); break;
            case DType::Int32: values[i] = double(a.values<int32_t>()[j]); break;
            case DType::UInt32: values[i] = double(a.values<uint32_t>()[j]); break;
            case DType::Int64: values[i] = double(a.values<int64_t>()[j]); break;
            case DType::Float32: values[i] = double(a.values<float>()[j]); break;
            case DType::Float64: values[i] = a.values<double>()[j]; break;
        }
    }
    double lo, hi;
    range_args(c, lo, hi);
    c.scene.backups().apply(vm, "volume.color_by_property", UpdateType::Color, [&](DataObject& work) {
        color_cells(static_cast<VolumeMeshObject&>(work), values, "property:" + name, lo, hi);
    });
    return ObjectRef{vm.id()};
}

Value clear_colors(FunctionCall& c) {
    VolumeMeshObject& vm = volume_arg(c, "volume.clear_colors");
    c.scene.backups().apply(vm, "volume.clear_colors", UpdateType::Color, [&](DataObject& work) {
        auto& w = static_cast<VolumeMeshObject&>(work);
        w.cell_colors().clear();
        w.colored_by().clear();
    });
    return ObjectRef{vm.id()};
}

Value remove_property(FunctionCall& c) {
    VolumeMeshObject& vm = volume_arg(c, "volume.remove_property");
    const Entity e = parse_entity(c.get_string("entity"));
    const std::string name = c.get_string("property");
    if (!vm.properties().find(e, name))
        throw InvalidInput("volume.remove_property: no " + std::string(entity_plural(e)) + " property '" + name + "'");
    // A property is no view-state part: the undo step keeps a copy of the mesh.
    c.scene.backups().apply(vm, "volume.remove_property", UpdateType::All,
                            [&](DataObject& work) { static_cast<VolumeMeshObject&>(work).properties().remove(e, name); });
    return ObjectRef{vm.id()};
}

Value quality(FunctionCall& c) {
    const VolumeMeshObject& vm = volume_arg(c, "volume.quality");
    const Quality q = measure_arg(c, vm);
    double lo = 0, hi = 0, sum = 0;
    int64_t n = 0, below = 0;
    const double threshold = c.has("threshold") ? c.get_double("threshold") : -INFINITY;
    for (double x : cell_quality(vm, q)) {
        if (std::isnan(x)) continue;
        lo = n ? std::min(lo, x) : x, hi = n ? std::max(hi, x) : x;
        sum += x, ++n, below += x < threshold;
    }
    ValueDict out;
    out["measure"] = std::string(quality_name(q));
    out["cells"] = n;
    out["min"] = n ? Scalar{lo} : Scalar{};
    out["max"] = n ? Scalar{hi} : Scalar{};
    out["mean"] = n ? Scalar{sum / double(n)} : Scalar{};
    if (c.has("threshold")) out["below_threshold"] = below;
    return out;
}

FunctionSpec spec(const char* name, const char* doc, std::vector<ParamSpec> params, Value (*fn)(FunctionCall&), bool changes = true) {
    FunctionSpec f;
    f.plugin = "volume";
    f.name = name;
    f.doc = doc;
    f.params = std::move(params);
    f.params.insert(f.params.begin(), required_param("obj", ValueType::Object, "the volume mesh"));
    f.fn = fn;
    f.changes_scene = changes;
    return f;
}

const std::vector<std::string> kMeasures = {"auto", "volume", "radius_ratio", "min_dihedral", "scaled_jacobian"};

void init(PluginContext& ctx) {
    ctx.info().description = "Volume mesh operations: boundary surface, cut plane, quality coloring";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    ctx.add_function(spec("boundary",
                          "Adds the boundary surface of a volume mesh as a new mesh (a TriangleMesh when every boundary face "
                          "is a triangle or triangulate is set, else a PolyMesh) and returns it. Its vertex_map gives each "
                          "surface vertex's index in the volume mesh; its normals point out of the volume.",
                          {param("triangulate", ValueType::Bool, "split polygons into triangles", false)}, boundary));
    ctx.add_function(spec("cut",
                          "Sets a cut plane: cells entirely on the side the normal points to are hidden, cells it crosses "
                          "are shown as the cut. plane=None removes the cut. Returns the number of kept, cut and removed "
                          "cells. Undoable.",
                          {param("plane", ValueType::Array, "(point, normal): ((px, py, pz), (nx, ny, nz)), or None")}, cut));
    ctx.add_function(spec("color_by_quality",
                          "Colors each cell by a quality measure (auto: radius ratio for tets, scaled Jacobian for hexes, "
                          "volume otherwise) through the viridis color map over [min, max] (default: the values' range). "
                          "Cells the measure does not apply to are grey. Undoable.",
                          {param("measure", ValueType::String, "quality measure", std::string("auto")).one_of(kMeasures),
                           param("min", ValueType::Double, "value shown darkest"), param("max", ValueType::Double, "value shown brightest")},
                          color_by_quality));
    ctx.add_function(spec("color_by_property",
                          "Colors each cell by a numeric cell property (one component of it) through the viridis color map. "
                          "Undoable.",
                          {required_param("property", ValueType::String, "cell property name"),
                           param("component", ValueType::Int, "component of a vector property", int64_t(0)).at_least(0),
                           param("min", ValueType::Double, "value shown darkest"), param("max", ValueType::Double, "value shown brightest")},
                          color_by_property));
    ctx.add_function(spec("clear_colors", "Removes the cell colors. Undoable.", {}, clear_colors));
    ctx.add_function(spec("remove_property", "Removes a property of one entity kind (del vm.properties.cells[name] calls it). Undoable.",
                          {required_param("entity", ValueType::String, "entity plural: vertices, edges, faces, cells, ...")
                               .one_of({"vertices", "edges", "halfedges", "faces", "halffaces", "cells", "mesh", "surface_elements"}),
                           required_param("property", ValueType::String, "property name")},
                          remove_property));
    ctx.add_function(spec("quality",
                          "Statistics of a cell quality measure: min, mean, max over the cells it applies to (and how many "
                          "fall below threshold, when given).",
                          {param("measure", ValueType::String, "quality measure", std::string("auto")).one_of(kMeasures),
                           param("threshold", ValueType::Double, "count the cells below this value")},
                          quality, false));
}

}  // namespace

OF_PLUGIN(init)
