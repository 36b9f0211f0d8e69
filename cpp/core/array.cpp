#include "openflipper/core/array.h"

#include "openflipper/core/errors.h"

namespace of {

namespace {

constexpr const char* kNames[] = {"bool", "uint8", "int32", "uint32", "int64", "float32", "float64"};
constexpr size_t kSizes[] = {1, 1, 4, 4, 8, 4, 8};

size_t element_count(const std::vector<int64_t>& shape) {
    size_t n = 1;
    for (int64_t d : shape) {
        if (d < 0) throw InvalidInput("array shape has a negative extent " + std::to_string(d));
        n *= size_t(d);
    }
    return n;
}

}  // namespace

size_t dtype_size(DType t) { return kSizes[size_t(t)]; }
const char* dtype_name(DType t) { return kNames[size_t(t)]; }

DType parse_dtype(const std::string& name) {
    for (size_t i = 0; i < std::size(kNames); ++i)
        if (name == kNames[i]) return DType(i);
    throw InvalidInput("unsupported array dtype '" + name + "' (bool, uint8, int32, uint32, int64, float32, float64)");
}

NdArray NdArray::from_bytes(DType dtype, std::vector<int64_t> shape, std::vector<std::byte> bytes) {
    size_t want = element_count(shape) * dtype_size(dtype);
    if (bytes.size() != want)
        throw InvalidInput("array of " + std::string(dtype_name(dtype)) + " needs " + std::to_string(want) + " bytes, got " +
                           std::to_string(bytes.size()));
    NdArray a;
    a.dtype = dtype;
    a.shape = std::move(shape);
    a.bytes = std::make_shared<const std::vector<std::byte>>(std::move(bytes));
    return a;
}

size_t NdArray::size() const { return element_count(shape); }

std::string NdArray::describe() const {
    std::string s = std::string(dtype_name(dtype)) + " (";
    for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    if (shape.size() == 1) s += ",";
    return s + ")";
}

bool NdArray::operator==(const NdArray& o) const {
    if (dtype != o.dtype || shape != o.shape) return false;
    if (bytes == o.bytes) return true;
    return nbytes() == o.nbytes() && (nbytes() == 0 || std::memcmp(data(), o.data(), nbytes()) == 0);
}

void NdArray::check_dtype(DType want) const {
    if (dtype != want)
        throw InvalidInput("array is " + describe() + ", expected dtype " + dtype_name(want));
}

}  // namespace of
