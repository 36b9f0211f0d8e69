#pragma once
// NdArray: an n-dimensional array of numbers or bools in C order, with
// immutable bytes shared between its copies. The data that values and
// commands carry (points, masks, index lists) without a copy per reader;
// the bindings convert it to and from numpy.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace of {

enum class DType : uint8_t { Bool, UInt8, Int32, UInt32, Int64, Float32, Float64 };

size_t dtype_size(DType t);          // bytes per element
const char* dtype_name(DType t);     // numpy's name: "bool", "uint8", ..., "float64"
DType parse_dtype(const std::string& name);  // inverse of dtype_name; throws InvalidInput

template <class T>
constexpr DType dtype_of();
template <> constexpr DType dtype_of<bool>() { return DType::Bool; }
template <> constexpr DType dtype_of<uint8_t>() { return DType::UInt8; }
template <> constexpr DType dtype_of<int32_t>() { return DType::Int32; }
template <> constexpr DType dtype_of<uint32_t>() { return DType::UInt32; }
template <> constexpr DType dtype_of<int64_t>() { return DType::Int64; }
template <> constexpr DType dtype_of<float>() { return DType::Float32; }
template <> constexpr DType dtype_of<double>() { return DType::Float64; }

struct NdArray {
    DType dtype = DType::Float64;
    std::vector<int64_t> shape;                        // empty: a 0-d array (one element)
    std::shared_ptr<const std::vector<std::byte>> bytes;  // never null once made

    // Takes the bytes (their size must be the shape's element count times the dtype's size;
    // throws InvalidInput otherwise).
    static NdArray from_bytes(DType dtype, std::vector<int64_t> shape, std::vector<std::byte> bytes);
    // Copies count elements of T from data.
    template <class T>
    static NdArray copy_of(const T* data, std::vector<int64_t> shape) {
        size_t n = 1;
        for (int64_t d : shape) n *= size_t(d);
        std::vector<std::byte> b(n * sizeof(T));
        if (n) std::memcpy(b.data(), data, b.size());
        return from_bytes(dtype_of<T>(), std::move(shape), std::move(b));
    }

    size_t size() const;    // number of elements
    size_t nbytes() const { return bytes ? bytes->size() : 0; }
    const std::byte* data() const { return bytes ? bytes->data() : nullptr; }
    // The elements as T; throws InvalidInput when the dtype is not T's.
    template <class T>
    std::span<const T> values() const {
        check_dtype(dtype_of<T>());
        return {reinterpret_cast<const T*>(data()), size()};
    }
    // The elements converted to T, whatever the dtype (bools as 0 and 1).
    template <class T>
    std::vector<T> converted() const {
        std::vector<T> out(size());
        auto fill = [&](auto span) { std::copy(span.begin(), span.end(), out.begin()); };
        switch (dtype) {
            case DType::Bool: fill(values<bool>()); break;
            case DType::UInt8: fill(values<uint8_t>()); break;
            case DType::Int32: fill(values<int32_t>()); break;
            case DType::UInt32: fill(values<uint32_t>()); break;
            case DType::Int64: fill(values<int64_t>()); break;
            case DType::Float32: fill(values<float>()); break;
            case DType::Float64: fill(values<double>()); break;
        }
        return out;
    }
    std::string describe() const;  // "float64 (740, 3)"
    bool operator==(const NdArray& o) const;  // same dtype, shape and bytes

private:
    void check_dtype(DType want) const;
};

}  // namespace of
