#pragma once
// Value: the typed values that flow through the function registry between
// C++, Python, the CLI, the app and the network.
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "openflipper/core/array.h"
#include "openflipper/core/data_object.h"

namespace of {

struct ObjectRef {
    ObjectId id = kNoObject;
    bool operator==(const ObjectRef&) const = default;
};

// A dict's values keep their type: counts stay ints, names stay strings.
using Scalar = std::variant<std::monostate, bool, int64_t, double, std::string>;
using ValueDict = std::map<std::string, Scalar>;

using Value = std::variant<std::monostate, bool, int64_t, double, std::string, ObjectRef,
                           std::vector<int64_t>, std::vector<double>, ValueDict, NdArray>;

// In the order of Value's alternatives.
enum class ValueType { None, Bool, Int, Double, String, Object, IntList, DoubleList, Dict, Array };

ValueType type_of(const Value& v);
const char* value_type_name(ValueType t);  // "int", "float", "object", ..., "array"
ValueType parse_value_type(const std::string& name);  // inverse; throws InvalidInput

// The Python literal that reproduces v in the script log ("scene.object(3)",
// "[1, 2]", "0.1", "of.array('float64', (740, 3), 'zlib+base64', '...')");
// doubles are written in their shortest round-trip form, so a replay is
// bit-exact; text that is not UTF-8 gets surrogate escapes (text.h).
std::string python_literal(const Value& v);
std::string python_literal(const Scalar& v);
std::string python_string_literal(const std::string& s);

}  // namespace of
