#pragma once
// Command: one scene-changing call as the recorder keeps it: what was done
// (op), with which typed parameters, in which order (seq), and which
// objects it created. Commands are the one stream that the script log,
// undo labels, the app's log, Python subscribers and other instances read;
// their JSON form is exact (doubles bit for bit, arrays encoded by
// array_codec.h) and carries no code.
//
// Ops and their parameters (objects are ObjectRefs, by the recording
// scene's ids):
//   load        path, force_triangles, as_type                 creates 1 object
//   add         parent (object or None), name and the other properties that
//               differ from a new object's; the data in `object`  creates 1 object
//   remove      object            clear       -
//   set_parent  object, group (object or None)
//   set         object, property, value   (object_properties.h)
//   set_array   object, name, value (array): copied in, announced as the array's update
//   write       object, name, value (array): a write through a numpy view, as written
//   update      object, what (UpdateType bits): m.update(...)
//   undo, redo  object            backup      object, description
//   call        plugin, function; `args` holds the bound arguments
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "openflipper/core/function_registry.h"
#include "openflipper/core/type_registry.h"

namespace of {

struct Command {
    uint64_t seq = 0;  // 1, 2, ... per scene
    std::string op;
    Args params;
    Args args;                            // op "call": the function's arguments, defaults filled in
    std::optional<EncodedObject> object;  // op "add": the object's data
    std::vector<ObjectId> created;        // objects this command added, in order

    // The object a command acts on (params["object"]), or kNoObject.
    ObjectId target() const;
    // Approximate bytes held (bounds the recorder's memory).
    size_t bytes() const;
    // A short description: "decimater.decimate", "set name", "write points", "undo".
    std::string label() const;
};

// The ops above; a command with another op is refused when read.
bool is_known_op(std::string_view op);

// Exact, JSON-safe forms (null, bool, int, float; {"float": "nan"}, {"bytes": base64} for
// text that is not UTF-8, {"object": id}, {"list[int]": [...]}, {"list[float]": [...]},
// {"dict": {...}}, {"array": {...}}) and their inverses, which throw InvalidInput
// naming what does not fit.
nlohmann::json value_to_json(const Value& v);
Value value_from_json(const nlohmann::json& j);
nlohmann::json command_to_json(const Command& c);
Command command_from_json(const nlohmann::json& j);
std::string command_to_json_text(const Command& c);
Command command_from_json_text(std::string_view text);

// Typed access to a command's parameters; throws InvalidInput naming the op and parameter.
const Value& command_param(const Command& c, const std::string& name);
ObjectId command_object(const Command& c, const std::string& name);  // an ObjectRef, or kNoObject for None
const std::string& command_string(const Command& c, const std::string& name);

}  // namespace of
