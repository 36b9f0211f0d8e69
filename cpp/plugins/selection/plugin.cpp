// selection: registers the mesh and point-cloud selectors and the direct,
// scriptable selection functions (select_vertices(obj, indices),
// invert_vertex_selection(obj), grow_face_selection(obj), ...).
// Interfaces: Selection. Batch: yes. Every call is recorded, so interactive
// selections (scene.select) replay as the explicit indices (an encoded array).
#include <span>
#include <string>
#include <vector>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/selector.h"
#include "openflipper/selection/selectors.h"

namespace {

using namespace of;

const std::vector<std::string> kPrimitives = {"vertex", "edge", "halfedge", "face"};

ParamSpec obj_param() { return required_param("obj", ValueType::Object, "the object (mesh or point cloud)"); }
ParamSpec prim_param(const std::string& def) {
    return param("primitive", ValueType::String, "vertex, edge, halfedge or face", Value{def}).one_of(kPrimitives);
}

FunctionSpec spec(std::string name, std::string doc, std::vector<ParamSpec> params, std::function<Value(FunctionCall&)> fn) {
    FunctionSpec s;
    s.name = std::move(name);
    s.doc = std::move(doc);
    s.params = std::move(params);
    s.fn = std::move(fn);
    return s;
}

std::shared_ptr<const sel::Selector> selector_of(DataObject& o) {
    return sel::SelectorRegistry::instance().get(o.type_name());
}

// The indices an "indices" argument names: int64 as given (no copy: a
// lasso's indices), other dtypes converted by the registry's rules.
std::span<const int64_t> index_span(const std::string& function, const NdArray& a, std::vector<int64_t>& scratch) {
    if (a.dtype == DType::Int64 && a.shape.size() == 1) return a.values<int64_t>();
    scratch = int_list_of(function + "(indices=...)", a);
    return scratch;
}

void announce(FunctionCall& c, DataObject& o, UpdateType t) {
    if (any(t)) c.scene.updated(o.id(), t);
}

void init(PluginContext& ctx) {
    ctx.info().description = "Selection: mesh and point-cloud selectors, scriptable selection functions";
    ctx.info().interfaces = {"Selection"};
    ctx.info().batch_ok = true;
    sel::register_mesh_selectors();
    sel::register_point_cloud_selector();
    ctx.on_shutdown([] {
        sel::unregister_mesh_selectors();
        sel::unregister_point_cloud_selector();
    });

    const std::pair<const char*, const char*> plurals[] = {
        {"vertices", "vertex"}, {"edges", "edge"}, {"halfedges", "halfedge"}, {"faces", "face"}};
    const std::pair<const char*, sel::Mode> modes[] = {
        {"select", sel::Mode::Select}, {"deselect", sel::Mode::Deselect}, {"toggle", sel::Mode::Toggle}};
    for (auto [plural, prim] : plurals)
        for (auto [verb, mode] : modes) {
            std::string p = prim;
            sel::Mode md = mode;
            ctx.add_function(spec(std::string(verb) + "_" + plural,
                                  std::string(verb == std::string("toggle") ? "Toggles" : verb == std::string("select") ? "Selects" : "Deselects") +
                                      " the " + plural + " with the given indices (all checked first: an out-of-range index raises IndexError and changes nothing).",
                                  {obj_param(), required_param("indices", ValueType::Array, std::string(p) + " indices (an int array or list)")},
                                  [p, md, name = std::string(verb) + "_" + plural](FunctionCall& c) -> Value {
                                      DataObject& o = c.get_object("obj");
                                      std::vector<int64_t> scratch;
                                      auto idx = index_span("selection." + name, std::get<NdArray>(c.args.at("indices")), scratch);
                                      return int64_t(sel::apply_selection(o, p, idx, md));
                                  }));
        }

    ctx.add_function(spec("select_all", "Selects every element of a primitive type.", {obj_param(), prim_param("vertex")},
                          [](FunctionCall& c) -> Value {
                              sel::set_all(c.get_object("obj"), c.get_string("primitive"), true);
                              return {};
                          }));
    ctx.add_function(spec("clear_selection", "Deselects every element of a primitive type (all types when primitive is empty).",
                          {obj_param(), param("primitive", ValueType::String, "primitive type, or empty for all", Value{std::string()})},
                          [](FunctionCall& c) -> Value {
                              DataObject& o = c.get_object("obj");
                              const std::string& p = c.get_string("primitive");
                              if (!p.empty()) {
                                  sel::set_all(o, p, false);
                              } else {
                                  for (auto& q : selector_of(o)->primitives()) sel::set_all(o, q, false);
                              }
                              return {};
                          }));
    ctx.add_function(spec("invert_selection", "Inverts the selection of a primitive type.", {obj_param(), prim_param("vertex")},
                          [](FunctionCall& c) -> Value {
                              sel::invert(c.get_object("obj"), c.get_string("primitive"));
                              return {};
                          }));
    for (const char* prim : {"vertex", "edge", "face"}) {
        std::string p = prim;
        ctx.add_function(spec("invert_" + p + "_selection", "Inverts the " + p + " selection.", {obj_param()},
                              [p](FunctionCall& c) -> Value {
                                  sel::invert(c.get_object("obj"), p);
                                  return {};
                              }));
        ctx.add_function(spec("grow_" + p + "_selection", "Grows the " + p + " selection by one ring (elements sharing a vertex).",
                              {obj_param()}, [p](FunctionCall& c) -> Value {
                                  DataObject& o = c.get_object("obj");
                                  sel::check_primitive(*selector_of(o), o, p);
                                  selector_of(o)->grow(o, p);
                                  return {};
                              }));
        ctx.add_function(spec("shrink_" + p + "_selection",
                              "Shrinks the " + p + " selection by one ring (the complement grown, complemented).",
                              {obj_param()}, [p](FunctionCall& c) -> Value {
                                  DataObject& o = c.get_object("obj");
                                  sel::check_primitive(*selector_of(o), o, p);
                                  selector_of(o)->shrink(o, p);
                                  return {};
                              }));
    }
    ctx.add_function(spec("grow_selection", "Grows a selection by one ring.", {obj_param(), prim_param("face")},
                          [](FunctionCall& c) -> Value {
                              DataObject& o = c.get_object("obj");
                              sel::check_primitive(*selector_of(o), o, c.get_string("primitive"));
                              selector_of(o)->grow(o, c.get_string("primitive"));
                              return {};
                          }));
    ctx.add_function(spec("shrink_selection", "Shrinks a selection by one ring.", {obj_param(), prim_param("face")},
                          [](FunctionCall& c) -> Value {
                              DataObject& o = c.get_object("obj");
                              sel::check_primitive(*selector_of(o), o, c.get_string("primitive"));
                              selector_of(o)->shrink(o, c.get_string("primitive"));
                              return {};
                          }));
    ctx.add_function(spec("convert_selection",
                          "Replaces the to_type selection by the from_type selection converted: vertex->edge/face needs all "
                          "vertices selected, face->vertex/edge takes the face's elements, edge<->halfedge both halves.",
                          {obj_param(),
                           required_param("from_type", ValueType::String, "source primitive type").one_of(kPrimitives),
                           required_param("to_type", ValueType::String, "target primitive type").one_of(kPrimitives)},
                          [](FunctionCall& c) -> Value {
                              DataObject& o = c.get_object("obj");
                              auto s = selector_of(o);
                              sel::check_primitive(*s, o, c.get_string("from_type"));
                              sel::check_primitive(*s, o, c.get_string("to_type"));
                              s->convert(o, c.get_string("from_type"), c.get_string("to_type"));
                              return {};
                          }));
    ctx.add_function(spec("delete_selection", "Deletes the selected elements (meshes: with their faces) and compacts.",
                          {obj_param(), prim_param("face")}, [](FunctionCall& c) -> Value {
                              DataObject& o = c.get_object("obj");
                              auto s = selector_of(o);
                              sel::check_primitive(*s, o, c.get_string("primitive"));
                              announce(c, o, s->delete_selected(o, c.get_string("primitive")));
                              return {};
                          }));
    ctx.add_function(spec("new_object_from_selection",
                          "Adds a new object holding the selected part (meshes: the selected faces, or the faces "
                          "whose vertices/edges are all selected) and returns it.",
                          {obj_param(), prim_param("face")}, [](FunctionCall& c) -> Value {
                              DataObject& o = c.get_object("obj");
                              auto s = selector_of(o);
                              sel::check_primitive(*s, o, c.get_string("primitive"));
                              auto copy = s->extract(o, c.get_string("primitive"));
                              ObjectId id = c.scene.add(std::move(copy));
                              return ObjectRef{id};
                          }));
}

}  // namespace

OF_PLUGIN(init)
