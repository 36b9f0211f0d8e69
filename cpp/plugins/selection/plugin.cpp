// selection: the direct, scriptable selection functions
// (select_vertices(obj, indices), invert_vertex_selection(obj),
// grow_face_selection(obj), select_elements(obj, "segment", indices), ...)
// over the selectors the types put in their TypeHooks::selector slot.
// Interfaces: Script. Batch: yes. Every call is recorded, so interactive
// selections (scene.select) replay as the explicit indices (an encoded array),
// and is one undo step that keeps only the selection masks.
#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "openflipper/core/backup.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/scene.h"
#include "openflipper/selection/selector.h"

namespace {

using namespace of;

const std::vector<std::string> kPrimitives = {"vertex", "edge", "halfedge", "face"};

ParamSpec obj_param() { return required_param("obj", ValueType::Object, "the object (any type with a selector)"); }
// The standard names are choices for forms; the object's selector has the last word (other types name their own).
ParamSpec prim_param(const std::string& def) {
    return param("primitive", ValueType::String, "vertex, edge, halfedge, face, or a primitive type of the object's type",
                 Value{def});
}

const char* const kUndoable = " Undoable (scene.undo restores the selection before).";

FunctionSpec spec(std::string name, std::string doc, std::vector<ParamSpec> params, std::function<Value(FunctionCall&)> fn,
                  const char* undo_note = kUndoable) {
    FunctionSpec s;
    s.name = std::move(name);
    s.doc = std::move(doc) + undo_note;
    s.params = std::move(params);
    s.fn = std::move(fn);
    return s;
}

// A selection change of the call's "obj", as one undo step that keeps only
// the selection (BackupStore::apply with UpdateType::Selection); change
// works on the copy apply hands it and returns the call's result.
Value change_selection(FunctionCall& c, const std::string& name, const std::function<Value(DataObject&)>& change) {
    Value result;
    c.scene.backups().apply(c.get_object("obj"), "selection." + name, UpdateType::Selection,
                            [&](DataObject& work) { result = change(work); });
    return result;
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

void init(PluginContext& ctx) {
    ctx.info().description = "Selection: scriptable selection functions over the types' selectors";
    ctx.info().interfaces = {"Script"};  // the selectors come with their types
    ctx.info().batch_ok = true;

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
                                      std::vector<int64_t> scratch;
                                      auto idx = index_span("selection." + name, std::get<NdArray>(c.args.at("indices")), scratch);
                                      return change_selection(c, name, [&](DataObject& o) -> Value {
                                          return int64_t(sel::apply_selection(o, p, idx, md));
                                      });
                                  }));
        }

    for (auto [verb, mode] : modes) {
        sel::Mode md = mode;
        ctx.add_function(spec(std::string(verb) + "_elements",
                              std::string("Applies '") + verb + "' to the elements of any primitive type with the given indices "
                                  "(all checked first: an out-of-range index raises IndexError and changes nothing).",
                              {obj_param(), required_param("primitive", ValueType::String, "a primitive type of the object's type"),
                               required_param("indices", ValueType::Array, "element indices (an int array or list)")},
                              [md, name = std::string(verb) + "_elements"](FunctionCall& c) -> Value {
                                  std::vector<int64_t> scratch;
                                  auto idx = index_span("selection." + name, std::get<NdArray>(c.args.at("indices")), scratch);
                                  return change_selection(c, name, [&](DataObject& o) -> Value {
                                      return int64_t(sel::apply_selection(o, c.get_string("primitive"), idx, md));
                                  });
                              }));
    }

    ctx.add_function(spec("select_all", "Selects every element of a primitive type.", {obj_param(), prim_param("vertex")},
                          [](FunctionCall& c) -> Value {
                              return change_selection(c, "select_all", [&](DataObject& o) -> Value {
                                  sel::set_all(o, c.get_string("primitive"), true);
                                  return {};
                              });
                          }));
    ctx.add_function(spec("clear_selection", "Deselects every element of a primitive type (all types when primitive is empty).",
                          {obj_param(), param("primitive", ValueType::String, "primitive type, or empty for all", Value{std::string()})},
                          [](FunctionCall& c) -> Value {
                              return change_selection(c, "clear_selection", [&](DataObject& o) -> Value {
                                  const std::string& p = c.get_string("primitive");
                                  if (!p.empty()) {
                                      sel::set_all(o, p, false);
                                  } else {
                                      for (auto& q : selector_of(o)->primitives()) sel::set_all(o, q, false);
                                  }
                                  return {};
                              });
                          }));
    ctx.add_function(spec("invert_selection", "Inverts the selection of a primitive type.", {obj_param(), prim_param("vertex")},
                          [](FunctionCall& c) -> Value {
                              return change_selection(c, "invert_selection", [&](DataObject& o) -> Value {
                                  sel::invert(o, c.get_string("primitive"));
                                  return {};
                              });
                          }));
    for (const char* prim : {"vertex", "edge", "face"}) {
        std::string p = prim;
        ctx.add_function(spec("invert_" + p + "_selection", "Inverts the " + p + " selection.", {obj_param()},
                              [p](FunctionCall& c) -> Value {
                                  return change_selection(c, "invert_" + p + "_selection", [&](DataObject& o) -> Value {
                                      sel::invert(o, p);
                                      return {};
                                  });
                              }));
        ctx.add_function(spec("grow_" + p + "_selection", "Grows the " + p + " selection by one ring (elements sharing a vertex).",
                              {obj_param()}, [p](FunctionCall& c) -> Value {
                                  return change_selection(c, "grow_" + p + "_selection", [&](DataObject& o) -> Value {
                                      sel::check_primitive(*selector_of(o), o, p);
                                      selector_of(o)->grow(o, p);
                                      return {};
                                  });
                              }));
        ctx.add_function(spec("shrink_" + p + "_selection",
                              "Shrinks the " + p + " selection by one ring (the complement grown, complemented).",
                              {obj_param()}, [p](FunctionCall& c) -> Value {
                                  return change_selection(c, "shrink_" + p + "_selection", [&](DataObject& o) -> Value {
                                      sel::check_primitive(*selector_of(o), o, p);
                                      selector_of(o)->shrink(o, p);
                                      return {};
                                  });
                              }));
    }
    ctx.add_function(spec("grow_selection", "Grows a selection by one ring.", {obj_param(), prim_param("face")},
                          [](FunctionCall& c) -> Value {
                              return change_selection(c, "grow_selection", [&](DataObject& o) -> Value {
                                  sel::check_primitive(*selector_of(o), o, c.get_string("primitive"));
                                  selector_of(o)->grow(o, c.get_string("primitive"));
                                  return {};
                              });
                          }));
    ctx.add_function(spec("shrink_selection", "Shrinks a selection by one ring.", {obj_param(), prim_param("face")},
                          [](FunctionCall& c) -> Value {
                              return change_selection(c, "shrink_selection", [&](DataObject& o) -> Value {
                                  sel::check_primitive(*selector_of(o), o, c.get_string("primitive"));
                                  selector_of(o)->shrink(o, c.get_string("primitive"));
                                  return {};
                              });
                          }));
    ctx.add_function(spec("convert_selection",
                          "Replaces the to_type selection by the from_type selection converted: vertex->edge/face needs all "
                          "vertices selected, face->vertex/edge takes the face's elements, edge<->halfedge both halves.",
                          {obj_param(),
                           required_param("from_type", ValueType::String, "source primitive type").one_of(kPrimitives),
                           required_param("to_type", ValueType::String, "target primitive type").one_of(kPrimitives)},
                          [](FunctionCall& c) -> Value {
                              return change_selection(c, "convert_selection", [&](DataObject& o) -> Value {
                                  auto s = selector_of(o);
                                  sel::check_primitive(*s, o, c.get_string("from_type"));
                                  sel::check_primitive(*s, o, c.get_string("to_type"));
                                  s->convert(o, c.get_string("from_type"), c.get_string("to_type"));
                                  return {};
                              });
                          }));
    ctx.add_function(spec("delete_selection",
                          "Deletes the selected elements (meshes: with their faces) and compacts; undoable (scene.undo). "
                          "Nothing selected: nothing changes and no undo step is added.",
                          {obj_param(), prim_param("face")}, [](FunctionCall& c) -> Value {
                              DataObject& o = c.get_object("obj");
                              auto s = selector_of(o);
                              const std::string& primitive = c.get_string("primitive");
                              sel::check_primitive(*s, o, primitive);
                              const auto mask = s->mask(o, primitive);
                              if (std::none_of(mask.begin(), mask.end(), [](uint8_t b) { return b != 0; })) return {};
                              // On a copy, swapped in with an undo step; a type without undo refuses, changing nothing.
                              c.scene.backups().apply(o, "selection.delete_selection", UpdateType::All,
                                                      [&](DataObject& work) { s->delete_selected(work, primitive); });
                              return {};
                          },
                          ""));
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
                          },
                          " The object it reads is unchanged; scene.remove takes the new one back."));
}

}  // namespace

OF_PLUGIN(init)
