#include "openflipper/core/array_codec.h"

#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "openflipper/core/errors.h"

namespace of {

using json = nlohmann::json;

namespace {

static_assert(std::endian::native == std::endian::little, "the encoded bytes are little-endian, as the machine's");

constexpr size_t kListMax = 16;               // arrays this small are written as plain lists
constexpr size_t kMaxElements = size_t(1) << 36;  // a decoded array beyond this is refused
constexpr size_t kMaxRanges = 4096;           // more runs than this: packed bits are smaller

std::string zlib_compress(const std::byte* data, size_t n) {
    uLongf bound = compressBound(uLong(n));
    std::string out(bound, '\0');
    int level = n > (size_t(4) << 20) ? 1 : 6;  // big arrays: fast, they barely compress better
    if (compress2(reinterpret_cast<Bytef*>(out.data()), &bound, reinterpret_cast<const Bytef*>(data), uLong(n), level) != Z_OK)
        throw std::runtime_error("zlib compression failed");
    out.resize(bound);
    return out;
}

std::vector<std::byte> zlib_decompress(std::string_view z, size_t expected) {
    // zlib expands at most ~1032:1: a claimed size beyond that is a forged header, not data.
    if (expected / 1100 > z.size() + 64) throw InvalidInput("encoded array: the data is too short for its shape");
    std::vector<std::byte> out(expected + 1);  // one spare byte: data longer than expected fails below
    uLongf got = uLongf(out.size());
    int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &got, reinterpret_cast<const Bytef*>(z.data()), uLong(z.size()));
    out.pop_back();
    if (rc != Z_OK || got != expected)
        throw InvalidInput("encoded array: the zlib data is corrupt or does not hold " + std::to_string(expected) + " bytes");
    return out;
}

template <class F>
void with_type(DType t, F&& f) {
    switch (t) {
        case DType::Bool: f(uint8_t{}); break;
        case DType::UInt8: f(uint8_t{}); break;
        case DType::Int32: f(int32_t{}); break;
        case DType::UInt32: f(uint32_t{}); break;
        case DType::Int64: f(int64_t{}); break;
        case DType::Float32: f(float{}); break;
        case DType::Float64: f(double{}); break;
    }
}

bool is_integer(DType t) { return t == DType::UInt8 || t == DType::Int32 || t == DType::UInt32 || t == DType::Int64; }

json list_of(const NdArray& a) {
    json data = json::array();
    with_type(a.dtype, [&](auto x) {
        using T = decltype(x);
        const T* p = reinterpret_cast<const T*>(a.data());
        for (size_t i = 0; i < a.size(); ++i) {
            if (a.dtype == DType::Bool) data.push_back(p[i] != 0);
            else if constexpr (std::is_floating_point_v<T>) data.push_back(double(p[i]));
            else data.push_back(p[i]);
        }
    });
    return data;
}

bool all_finite(const NdArray& a) {
    bool ok = true;
    with_type(a.dtype, [&](auto x) {
        using T = decltype(x);
        if constexpr (std::is_floating_point_v<T>) {
            const T* p = reinterpret_cast<const T*>(a.data());
            for (size_t i = 0; i < a.size() && ok; ++i) ok = std::isfinite(p[i]);
        }
    });
    return ok;
}

// Wrapping differences of 1-D integers, and their inverse.
template <class T>
void delta(std::byte* bytes, size_t n, bool forward) {
    using U = std::make_unsigned_t<T>;
    U* p = reinterpret_cast<U*>(bytes);
    if (forward) {
        for (size_t i = n; i-- > 1;) p[i] = U(p[i] - p[i - 1]);
    } else {
        for (size_t i = 1; i < n; ++i) p[i] = U(p[i] + p[i - 1]);
    }
}

void delta_bytes(DType t, std::byte* bytes, size_t n, bool forward) {
    with_type(t, [&](auto x) {
        using T = decltype(x);
        if constexpr (std::is_integral_v<T>) delta<T>(bytes, n, forward);
    });
}

template <class T>
bool ascending(const NdArray& a) {
    auto v = std::span(reinterpret_cast<const T*>(a.data()), a.size());
    for (size_t i = 1; i < v.size(); ++i)
        if (v[i] < v[i - 1]) return false;
    return true;
}

std::string packed_bits(const NdArray& a) {
    const auto* p = reinterpret_cast<const uint8_t*>(a.data());
    std::vector<std::byte> bits((a.size() + 7) / 8);
    for (size_t i = 0; i < a.size(); ++i)
        if (p[i]) bits[i >> 3] |= std::byte(1u << (i & 7));
    std::string z = zlib_compress(bits.data(), bits.size());
    return base64_encode(z.data(), z.size());
}

json runs_of(const NdArray& a, size_t limit) {
    const auto* p = reinterpret_cast<const uint8_t*>(a.data());
    json out = json::array();
    size_t n = a.size(), runs = 0;
    for (size_t i = 0; i < n;) {
        if (!p[i]) {
            ++i;
            continue;
        }
        size_t j = i;
        while (j < n && p[j]) ++j;
        if (++runs > limit) return nullptr;
        out.push_back(i);
        out.push_back(j);
        i = j;
    }
    return out;
}

std::vector<int64_t> parse_shape(const json& j) {
    if (!j.is_array()) throw InvalidInput("encoded array: 'shape' must be a list of sizes");
    std::vector<int64_t> shape;
    size_t n = 1;
    for (auto& d : j) {
        if (!d.is_number_integer() || d.get<int64_t>() < 0) throw InvalidInput("encoded array: 'shape' holds " + d.dump() + ", not a size");
        auto extent = size_t(d.get<int64_t>());
        if (extent && n > kMaxElements / extent) throw InvalidInput("encoded array: shape " + j.dump() + " is too large");
        n *= extent;
        shape.push_back(int64_t(extent));
    }
    return shape;
}

size_t count(const std::vector<int64_t>& shape) {
    size_t n = 1;
    for (int64_t d : shape) n *= size_t(d);
    return n;
}

const std::string& field_string(const json& j, const char* key) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_string()) throw InvalidInput(std::string("encoded array: '") + key + "' must be a string");
    return it->get_ref<const std::string&>();
}

NdArray from_list(DType t, std::vector<int64_t> shape, const json& data) {
    size_t n = count(shape);
    if (!data.is_array() || data.size() != n)
        throw InvalidInput("encoded array: a 'list' of " + std::to_string(n) + " values is expected");
    std::vector<std::byte> bytes(n * dtype_size(t));
    with_type(t, [&](auto x) {
        using T = decltype(x);
        T* p = reinterpret_cast<T*>(bytes.data());
        for (size_t i = 0; i < n; ++i) {
            const json& v = data[i];
            if (t == DType::Bool) {
                if (!v.is_boolean()) throw InvalidInput("encoded array: bool list holds " + v.dump());
                p[i] = T(v.get<bool>());
            } else if constexpr (std::is_floating_point_v<T>) {
                if (!v.is_number()) throw InvalidInput("encoded array: float list holds " + v.dump());
                p[i] = T(v.get<double>());
            } else {
                if (!v.is_number_integer()) throw InvalidInput("encoded array: integer list holds " + v.dump());
                const bool huge = v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max());
                const int64_t iv = huge ? 0 : v.get<int64_t>();
                if (huge || iv < int64_t(std::numeric_limits<T>::min()) ||
                    (iv > 0 && uint64_t(iv) > uint64_t(std::numeric_limits<T>::max())))
                    throw InvalidInput("encoded array: " + v.dump() + " does not fit " + dtype_name(t));
                p[i] = T(iv);
            }
        }
    });
    return NdArray::from_bytes(t, std::move(shape), std::move(bytes));
}

NdArray from_ranges(std::vector<int64_t> shape, const json& data) {
    if (shape.size() != 1) throw InvalidInput("encoded array: 'ranges' needs a 1-D bool array");
    size_t n = count(shape);
    if (!data.is_array() || data.size() % 2) throw InvalidInput("encoded array: 'ranges' must be a flat list of start, stop pairs");
    std::vector<std::byte> bytes(n);
    int64_t last = 0;
    for (size_t k = 0; k < data.size(); k += 2) {
        if (!data[k].is_number_integer() || !data[k + 1].is_number_integer())
            throw InvalidInput("encoded array: ranges hold " + data[k].dump() + ", " + data[k + 1].dump());
        int64_t a = data[k].get<int64_t>(), b = data[k + 1].get<int64_t>();
        if (a < last || b < a || b > int64_t(n))
            throw InvalidInput("encoded array: range [" + std::to_string(a) + ", " + std::to_string(b) +
                               ") is out of order or beyond " + std::to_string(n));
        std::memset(bytes.data() + a, 1, size_t(b - a));
        last = b;
    }
    return NdArray::from_bytes(DType::Bool, std::move(shape), std::move(bytes));
}

}  // namespace

json encode_array(const NdArray& a) {
    json j;
    j["dtype"] = dtype_name(a.dtype);
    j["shape"] = a.shape;
    const size_t n = a.size();
    if (n <= kListMax && all_finite(a)) {
        j["encoding"] = "list";
        j["data"] = list_of(a);
        return j;
    }
    if (a.dtype == DType::Bool) {
        json runs = a.shape.size() == 1 ? runs_of(a, kMaxRanges) : json(nullptr);
        std::string bits = packed_bits(a);
        if (!runs.is_null() && runs.dump().size() <= bits.size()) {
            j["encoding"] = "ranges";
            j["data"] = std::move(runs);
        } else {
            j["encoding"] = "bits+zlib+base64";
            j["data"] = std::move(bits);
        }
        return j;
    }
    bool use_delta = false;
    if (a.shape.size() == 1 && is_integer(a.dtype) && n > 1)
        with_type(a.dtype, [&](auto x) { use_delta = ascending<decltype(x)>(a); });
    if (use_delta) {
        std::vector<std::byte> d(a.data(), a.data() + a.nbytes());
        delta_bytes(a.dtype, d.data(), n, true);
        std::string z = zlib_compress(d.data(), d.size());
        j["encoding"] = "delta+zlib+base64";
        j["data"] = base64_encode(z.data(), z.size());
        return j;
    }
    std::string z = zlib_compress(a.data(), a.nbytes());
    j["encoding"] = "zlib+base64";
    j["data"] = base64_encode(z.data(), z.size());
    return j;
}

NdArray decode_array(const json& j) {
    if (!j.is_object()) throw InvalidInput("encoded array: expected an object {dtype, shape, encoding, data}, got " + j.dump().substr(0, 80));
    DType t = parse_dtype(field_string(j, "dtype"));
    std::vector<int64_t> shape = parse_shape(j.value("shape", json()));
    const std::string& encoding = field_string(j, "encoding");
    auto data = j.find("data");
    if (data == j.end()) throw InvalidInput("encoded array: no 'data'");
    const size_t n = count(shape);
    if (encoding == "list") return from_list(t, std::move(shape), *data);
    if (encoding == "ranges") {
        if (t != DType::Bool) throw InvalidInput("encoded array: 'ranges' encodes bool arrays, not " + std::string(dtype_name(t)));
        return from_ranges(std::move(shape), *data);
    }
    if (!data->is_string()) throw InvalidInput("encoded array: '" + encoding + "' data must be a string");
    std::string z = base64_decode(data->get_ref<const std::string&>());
    if (encoding == "bits+zlib+base64") {
        if (t != DType::Bool) throw InvalidInput("encoded array: packed bits encode bool arrays, not " + std::string(dtype_name(t)));
        std::vector<std::byte> bits = zlib_decompress(z, (n + 7) / 8);
        std::vector<std::byte> bytes(n);
        for (size_t i = 0; i < n; ++i) bytes[i] = std::byte((unsigned(bits[i >> 3]) >> (i & 7)) & 1u);
        return NdArray::from_bytes(t, std::move(shape), std::move(bytes));
    }
    if (encoding == "base64") {  // raw bytes, uncompressed (never written; read for hand-made logs)
        std::vector<std::byte> bytes(z.size());
        std::memcpy(bytes.data(), z.data(), z.size());
        return NdArray::from_bytes(t, std::move(shape), std::move(bytes));
    }
    if (encoding == "zlib+base64" || encoding == "delta+zlib+base64") {
        std::vector<std::byte> bytes = zlib_decompress(z, n * dtype_size(t));
        if (t == DType::Bool)
            for (auto& b : bytes)
                if (unsigned(b) > 1) throw InvalidInput("encoded array: a bool array holds a byte other than 0 and 1");
        if (encoding[0] == 'd') {
            if (shape.size() != 1 || !is_integer(t)) throw InvalidInput("encoded array: 'delta' encodes 1-D integer arrays");
            delta_bytes(t, bytes.data(), n, false);
        }
        return NdArray::from_bytes(t, std::move(shape), std::move(bytes));
    }
    throw InvalidInput("encoded array: unknown encoding '" + encoding +
                       "' (list, base64, zlib+base64, delta+zlib+base64, bits+zlib+base64, ranges)");
}

std::string encode_array_text(const NdArray& a) { return encode_array(a).dump(); }

NdArray decode_array_text(std::string_view text) {
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded()) throw InvalidInput("encoded array: not JSON");
    return decode_array(j);
}

std::string array_literal(const NdArray& a) {
    json j = encode_array(a);
    std::string shape = "(";
    for (size_t i = 0; i < a.shape.size(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape[i]);
    shape += a.shape.size() == 1 ? ",)" : ")";
    std::string data;
    if (j["data"].is_string()) {
        data = "'" + j["data"].get<std::string>() + "'";  // base64 needs no escapes
    } else {  // a list, with JSON's true/false as Python's True/False
        for (auto& v : j["data"])
            data += (data.empty() ? "" : ", ") + std::string(v.is_boolean() ? (v.get<bool>() ? "True" : "False") : v.dump());
        data = "[" + data + "]";
    }
    return "of.array('" + std::string(dtype_name(a.dtype)) + "', " + shape + ", '" + j["encoding"].get<std::string>() + "', " + data + ")";
}

std::string base64_encode(const void* data, size_t n) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* p = static_cast<const unsigned char*>(data);
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    for (size_t i = 0; i < n; i += 3) {
        uint32_t w = uint32_t(p[i]) << 16;
        if (i + 1 < n) w |= uint32_t(p[i + 1]) << 8;
        if (i + 2 < n) w |= uint32_t(p[i + 2]);
        out += digits[(w >> 18) & 63];
        out += digits[(w >> 12) & 63];
        out += i + 1 < n ? digits[(w >> 6) & 63] : '=';
        out += i + 2 < n ? digits[w & 63] : '=';
    }
    return out;
}

std::string base64_decode(std::string_view text) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    if (text.size() % 4) throw InvalidInput("base64 text of " + std::to_string(text.size()) + " characters (not a multiple of 4)");
    std::string out;
    out.reserve(text.size() / 4 * 3);
    for (size_t i = 0; i < text.size(); i += 4) {
        int v[4];
        int pad = 0;
        for (int k = 0; k < 4; ++k) {
            char c = text[i + size_t(k)];
            if (c == '=' && i + 4 == text.size() && k >= 2) {
                v[k] = 0;
                ++pad;
            } else if (pad || (v[k] = value(c)) < 0) {
                throw InvalidInput("base64 text holds '" + std::string(1, c) + "' at " + std::to_string(i + size_t(k)));
            }
        }
        uint32_t w = uint32_t(v[0]) << 18 | uint32_t(v[1]) << 12 | uint32_t(v[2]) << 6 | uint32_t(v[3]);
        out += char((w >> 16) & 255);
        if (pad < 2) out += char((w >> 8) & 255);
        if (pad < 1) out += char(w & 255);
    }
    return out;
}

}  // namespace of
