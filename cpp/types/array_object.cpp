#include "openflipper/types/array_object.h"

#include <algorithm>
#include <cstring>
#include <set>

#include "openflipper/core/errors.h"

namespace of {

namespace {

size_t product(const std::vector<int64_t>& shape) {
    size_t n = 1;
    for (int64_t d : shape) n *= size_t(d);
    return n;
}

std::string shape_text(const std::vector<int64_t>& shape) {
    std::string s = "(";
    for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    return s + (shape.size() == 1 ? ",)" : ")");
}

}  // namespace

ArrayObject::ArrayObject(std::string type_name, Schema schema) : DataObject(std::move(type_name)), schema_(std::move(schema)) {
    if (!schema_) throw InvalidInput(this->type_name() + ": array schema is missing");
    std::set<std::string> seen;
    for (const ArraySpec& s : *schema_) {
        if (s.name.empty()) throw InvalidInput(this->type_name() + ": an array has an empty name");
        if (!seen.insert(s.name).second) throw InvalidInput(this->type_name() + ": array '" + s.name + "' is declared twice");
        for (int64_t d : s.row_shape)
            if (d < 0) throw InvalidInput(this->type_name() + ": array '" + s.name + "' has a negative row extent");
        buffers_.push_back(std::make_shared<Buffer>());
    }
}

int ArrayObject::find(const std::string& name) const {
    for (size_t i = 0; i < schema_->size(); ++i)
        if ((*schema_)[i].name == name) return int(i);
    return -1;
}

size_t ArrayObject::index(const std::string& name) const {
    int i = find(name);
    if (i < 0) {
        std::string names;
        for (auto& s : *schema_) names += (names.empty() ? "" : ", ") + s.name;
        throw InvalidInput(type_name() + " has no array '" + name + "' (has: " + (names.empty() ? "none" : names) + ")");
    }
    return size_t(i);
}

std::vector<int64_t> ArrayObject::shape(const std::string& name) const {
    std::vector<int64_t> s{int64_t(rows(name))};
    const auto& row = spec(name).row_shape;
    s.insert(s.end(), row.begin(), row.end());
    return s;
}

size_t ArrayObject::row_size(const std::string& name) const { return product(spec(name).row_shape); }

void ArrayObject::check_dtype(const std::string& name, DType want) const {
    const ArraySpec& s = spec(name);
    if (s.dtype != want)
        throw InvalidInput(type_name() + " array '" + name + "' is " + dtype_name(s.dtype) + ", not " + dtype_name(want));
}

NdArray ArrayObject::array(const std::string& name) const {
    const Buffer& b = buffer(name);
    return NdArray::from_bytes(spec(name).dtype, shape(name), b.bytes);
}

void ArrayObject::set_array(const std::string& name, const NdArray& a) {
    const ArraySpec& s = spec(name);
    std::vector<int64_t> want_row = s.row_shape;
    bool ok = a.dtype == s.dtype && a.shape.size() == want_row.size() + 1 &&
              std::equal(want_row.begin(), want_row.end(), a.shape.begin() + 1);
    if (!ok) {
        std::vector<int64_t> want{-1};
        want.insert(want.end(), want_row.begin(), want_row.end());
        std::string w = shape_text(want);
        w.replace(1, 2, "n");
        throw InvalidInput(type_name() + " array '" + name + "' must be " + dtype_name(s.dtype) + " " + w + ", got " +
                           a.describe());
    }
    Buffer& b = buffer(name);
    size_t n = size_t(a.shape[0]);
    if (n == b.rows) {
        if (a.nbytes()) std::memcpy(b.bytes.data(), a.data(), a.nbytes());
        return;
    }
    auto fresh = std::make_shared<Buffer>();
    fresh->bytes.assign(a.data(), a.data() + a.nbytes());
    fresh->rows = n;
    buffers_[index(name)] = std::move(fresh);
}

void ArrayObject::resize(const std::string& name, size_t n) {
    Buffer& b = buffer(name);
    if (n == b.rows) return;
    auto fresh = std::make_shared<Buffer>();
    const size_t row_bytes = row_size(name) * dtype_size(spec(name).dtype);
    fresh->bytes.assign(n * row_bytes, std::byte{0});
    if (const size_t kept = std::min(n, b.rows) * row_bytes) std::memcpy(fresh->bytes.data(), b.bytes.data(), kept);
    fresh->rows = n;
    buffers_[index(name)] = std::move(fresh);
}

BoundingBox ArrayObject::bounding_box() const {
    BoundingBox box;
    int i = find("points");
    if (i < 0 || (*schema_)[size_t(i)].row_shape != std::vector<int64_t>{3}) return box;
    const Buffer& b = *buffers_[size_t(i)];
    DType t = (*schema_)[size_t(i)].dtype;
    for (size_t r = 0; r < b.rows; ++r) {
        double p[3];
        for (size_t k = 0; k < 3; ++k) {
            if (t == DType::Float64) std::memcpy(&p[k], b.bytes.data() + (3 * r + k) * 8, 8);
            else if (t == DType::Float32) {
                float f;
                std::memcpy(&f, b.bytes.data() + (3 * r + k) * 4, 4);
                p[k] = f;
            } else {
                return {};
            }
        }
        box.extend(p);
    }
    return box;
}

const ArrayObject& ArrayObject::same_type(const DataObject& other) const {
    const auto* o = as_array_object(&other);
    if (!o || o->type_name() != type_name() || *o->schema_ != *schema_)
        throw InvalidInput("cannot exchange the data of a " + type_name() + " with a " + other.type_name());
    return *o;
}

std::unique_ptr<DataObject> ArrayObject::clone() const {
    auto copy = std::make_unique<ArrayObject>(type_name(), schema_);
    copy_base_into(*copy);
    for (size_t i = 0; i < buffers_.size(); ++i) *copy->buffers_[i] = *buffers_[i];
    copy->attributes = attributes;
    return copy;
}

void ArrayObject::assign_data(const DataObject& src) {
    const ArrayObject& o = same_type(src);
    for (size_t i = 0; i < buffers_.size(); ++i) {
        if (buffers_[i]->rows == o.buffers_[i]->rows)
            std::copy(o.buffers_[i]->bytes.begin(), o.buffers_[i]->bytes.end(), buffers_[i]->bytes.begin());
        else
            buffers_[i] = std::make_shared<Buffer>(*o.buffers_[i]);
    }
    attributes = o.attributes;
}

void ArrayObject::swap_data(DataObject& other) {
    auto& o = const_cast<ArrayObject&>(same_type(other));
    for (size_t i = 0; i < buffers_.size(); ++i) {
        Buffer& a = *buffers_[i];
        Buffer& b = *o.buffers_[i];
        if (a.rows == b.rows)
            std::swap_ranges(a.bytes.begin(), a.bytes.end(), b.bytes.begin());  // in place: views stay valid
        else
            std::swap(buffers_[i], o.buffers_[i]);
    }
    std::swap(attributes, o.attributes);
}

size_t ArrayObject::data_bytes() const {
    size_t n = sizeof(*this);
    for (auto& b : buffers_) n += b->bytes.size();
    return n;
}

ArrayObject* as_array_object(DataObject* obj) { return dynamic_cast<ArrayObject*>(obj); }
const ArrayObject* as_array_object(const DataObject* obj) { return dynamic_cast<const ArrayObject*>(obj); }

namespace {

const ArrayObject& checked(const DataObject& obj, const std::string& type_name) {
    const auto* o = as_array_object(&obj);
    if (!o || o->type_name() != type_name)
        throw InvalidInput("expected a " + type_name + ", got a " + obj.type_name());
    return *o;
}

}  // namespace

TypeHooks array_object_hooks(const std::string& type_name, std::vector<ArraySpec> schema) {
    auto shared = std::make_shared<const std::vector<ArraySpec>>(std::move(schema));
    static_cast<void>(ArrayObject(type_name, shared));  // validates the schema now, not at the first create
    TypeHooks h;
    h.create = [type_name, shared] { return std::make_unique<ArrayObject>(type_name, shared); };
    h.encode = [type_name](const DataObject& obj) {
        const ArrayObject& o = checked(obj, type_name);
        EncodedObject e;
        e.type = type_name;
        for (const ArraySpec& s : o.schema()) e.arrays.emplace(s.name, o.array(s.name));
        e.attributes = o.attributes;
        return e;
    };
    h.decode = [type_name, shared](const EncodedObject& e) -> std::unique_ptr<DataObject> {
        if (e.type != type_name) throw InvalidInput("cannot decode a " + e.type + " as a " + type_name);
        auto o = std::make_unique<ArrayObject>(type_name, shared);
        for (auto& [name, a] : e.arrays) o->set_array(name, a);  // unknown names throw, naming the type's arrays
        o->attributes = e.attributes;
        return o;
    };
    h.arrays = [type_name](DataObject& obj) {
        auto& o = const_cast<ArrayObject&>(checked(obj, type_name));
        std::vector<ArraySlot> slots;
        for (const ArraySpec& s : o.schema()) slots.push_back({s.name, o.data(s.name), s.dtype, o.shape(s.name), s.update});
        return slots;
    };
    h.assign_array = [type_name](DataObject& obj, const std::string& name, const NdArray& a) {  // any row count
        const_cast<ArrayObject&>(checked(obj, type_name)).set_array(name, a);
    };
    return h;
}

}  // namespace of
