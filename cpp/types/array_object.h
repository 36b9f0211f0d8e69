#pragma once
// ArrayObject: a data object made of named, typed arrays, for types whose
// data is defined outside the C++ core (a Python plug-in's polyline with
// "points", "segments" and its selection masks). Each array is an owned,
// mutable buffer of rows (a dtype, the shape of one row, a row count) that
// Python sees as a writable numpy view without a copy.
//
// Clone, assign_data and swap_data work on any schema, so undo works:
// arrays whose shapes match are copied or exchanged in place (views stay
// valid and see the restored data); a changed row count gives the array
// new storage (a view taken before keeps the old one). The bounding box
// comes from the "points" array ((n, 3) float64 or float32) when there is one.
//
// array_object_hooks() gives a type made of such arrays the hooks that need
// nothing but the arrays: create, encode/decode (the recorder's log and
// replay), arrays and assign_array.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "openflipper/core/array.h"
#include "openflipper/core/data_object.h"
#include "openflipper/core/type_registry.h"
#include "openflipper/core/value.h"

namespace of {

struct ArraySpec {
    std::string name;                          // "points", "segments", "selection.vertices"
    DType dtype = DType::Float64;
    std::vector<int64_t> row_shape;            // {3} for points; {} for one value per row
    UpdateType update = UpdateType::Geometry;  // what a write through its view changes
    bool operator==(const ArraySpec&) const = default;
};

class ArrayObject : public DataObject {
public:
    using Schema = std::shared_ptr<const std::vector<ArraySpec>>;
    // Every array starts with 0 rows. Throws InvalidInput for a schema with
    // an empty or repeated name or a negative row extent.
    ArrayObject(std::string type_name, Schema schema);

    const std::vector<ArraySpec>& schema() const { return *schema_; }
    const Schema& shared_schema() const { return schema_; }
    bool has_array(const std::string& name) const { return find(name) >= 0; }
    // Throws InvalidInput naming the type's arrays when there is no such array.
    const ArraySpec& spec(const std::string& name) const { return (*schema_)[index(name)]; }

    size_t rows(const std::string& name) const { return buffer(name).rows; }
    std::vector<int64_t> shape(const std::string& name) const;  // (rows, *row_shape)
    size_t row_size(const std::string& name) const;             // elements per row
    std::byte* data(const std::string& name) { return buffer(name).bytes.data(); }
    const std::byte* data(const std::string& name) const { return buffer(name).bytes.data(); }
    // The elements as T (InvalidInput when the array's dtype is not T's).
    template <class T>
    std::span<T> values(const std::string& name) {
        check_dtype(name, dtype_of<T>());
        return {reinterpret_cast<T*>(data(name)), rows(name) * row_size(name)};
    }
    template <class T>
    std::span<const T> values(const std::string& name) const {
        check_dtype(name, dtype_of<T>());
        return {reinterpret_cast<const T*>(data(name)), rows(name) * row_size(name)};
    }
    // Keeps an array's current storage alive (numpy views hold it).
    std::shared_ptr<const void> storage(const std::string& name) const { return buffers_[index(name)]; }

    // A copy of one array / its contents replaced by a (rows, *row_shape)
    // array of the spec's dtype (InvalidInput naming the array otherwise,
    // nothing changed). Same row count: copied in place; else new storage.
    NdArray array(const std::string& name) const;
    void set_array(const std::string& name, const NdArray& a);
    // Resizes an array to n rows; new rows are zero (masks start cleared).
    void resize(const std::string& name, size_t n);

    ValueDict attributes;  // small scalars the type keeps with its arrays ("closed": true)

    BoundingBox bounding_box() const override;
    std::unique_ptr<DataObject> clone() const override;
    void assign_data(const DataObject& src) override;  // src: an ArrayObject of the same type
    void swap_data(DataObject& other) override;        // other: an ArrayObject of the same type
    size_t data_bytes() const override;

private:
    struct Buffer {
        std::vector<std::byte> bytes;
        size_t rows = 0;
    };
    int find(const std::string& name) const;
    size_t index(const std::string& name) const;  // throws InvalidInput
    Buffer& buffer(const std::string& name) { return *buffers_[index(name)]; }
    const Buffer& buffer(const std::string& name) const { return *buffers_[index(name)]; }
    void check_dtype(const std::string& name, DType want) const;
    const ArrayObject& same_type(const DataObject& other) const;  // throws InvalidInput

    Schema schema_;
    std::vector<std::shared_ptr<Buffer>> buffers_;  // parallel to the schema
};

ArrayObject* as_array_object(DataObject* obj);
const ArrayObject* as_array_object(const DataObject* obj);

// create, encode, decode, arrays and assign_array for a type whose objects
// are ArrayObjects of this schema. decode checks every array against the
// schema (InvalidInput naming the array) and that arrays it does not know
// are absent.
TypeHooks array_object_hooks(const std::string& type_name, std::vector<ArraySpec> schema);

}  // namespace of
