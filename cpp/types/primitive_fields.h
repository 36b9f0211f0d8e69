#pragma once
// The one table of the primitive objects' parameters: for each type its
// fields (name, type, doc, getter and setter). The type plug-in derives
// info, encode and decode from it, and the Python bindings their
// constructors and properties, so a parameter is declared once.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/type_registry.h"
#include "openflipper/core/value.h"

namespace of {

struct PrimitiveField {
    std::string name;
    ValueType type = ValueType::Double;  // Double, Bool, String or DoubleList (3 numbers)
    std::string doc;
    std::function<Value(const DataObject&)> get;
    // Sets the field (InvalidInput on a value of the wrong type or length;
    // the object's validate() checks ranges).
    std::function<void(DataObject&, const Value&)> set;
};

struct PrimitiveType {
    std::string name;  // "Light"
    std::string description;
    std::function<std::unique_ptr<DataObject>()> create;
    std::function<void(const DataObject&)> validate;  // throws InvalidInput
    std::vector<PrimitiveField> fields;

    const PrimitiveField& field(const std::string& name) const;  // InvalidInput listing the fields
};

// Plane, Sphere, Light, Camera, Coordsys.
const std::vector<PrimitiveType>& primitive_types();
const PrimitiveType* primitive_type(const std::string& name);  // nullptr if not a primitive

// Sets several fields on a copy, validates it, then assigns it to obj: on
// InvalidInput obj is unchanged.
void set_primitive_fields(DataObject& obj, const std::map<std::string, Value>& values);

ValueDict primitive_info(const DataObject& obj);
EncodedObject encode_primitive(const DataObject& obj);
std::unique_ptr<DataObject> decode_primitive(const EncodedObject& e);

}  // namespace of
