#pragma once
// Value: the typed values that flow through the function registry between
// C++, Python, the CLI, the app and the network.
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "openflipper/core/data_object.h"

namespace of {

struct ObjectRef {
    ObjectId id = kNoObject;
    bool operator==(const ObjectRef&) const = default;
};

using NumberDict = std::map<std::string, double>;

using Value = std::variant<std::monostate, bool, int64_t, double, std::string, ObjectRef,
                           std::vector<int64_t>, std::vector<double>, NumberDict>;

enum class ValueType { None, Bool, Int, Double, String, Object, IntList, DoubleList, Dict };

ValueType type_of(const Value& v);
const char* value_type_name(ValueType t);  // "int", "float", "object", ...

// The Python literal that reproduces v in the script log ("scene.object(3)",
// "[1, 2]", "0.1"); doubles are written with 17 significant digits so a
// replay is bit-exact.
std::string python_literal(const Value& v);
std::string python_string_literal(const std::string& s);

}  // namespace of
