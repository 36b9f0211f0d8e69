#pragma once
// ArrayCodec: NdArrays as JSON-safe text, exactly (doubles bit for bit),
// for the recorder's commands, the script log and the network:
//   {"dtype": "float64", "shape": [740, 3], "encoding": E, "data": D}
// Encodings (the encoder picks the smallest that applies):
//   "list"               D is the flat list of the values (small arrays with finite values)
//   "zlib+base64"        D is base64 of the zlib-compressed little-endian bytes in C order
//   "delta+zlib+base64"  1-D integers: the same, of the first value and the differences
//                        (wrapping), which compress well for sorted index lists
//   "bits+zlib+base64"   bools: packed 8 per byte, least significant bit first
//   "ranges"             1-D bools: D is [start0, stop0, start1, stop1, ...], the runs of True
//   "base64"             (read only) D is base64 of the raw bytes
// Decoding checks everything (dtype, shape, sizes, ranges) and throws
// InvalidInput naming what is wrong: a log may come from anywhere.
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "openflipper/core/array.h"

namespace of {

nlohmann::json encode_array(const NdArray& a);
NdArray decode_array(const nlohmann::json& j);

// The same as JSON text, and the script-log literal of.array('float64', (740, 3), 'zlib+base64', '...').
std::string encode_array_text(const NdArray& a);
NdArray decode_array_text(std::string_view json_text);
std::string array_literal(const NdArray& a);

std::string base64_encode(const void* data, size_t n);
std::string base64_decode(std::string_view text);  // throws InvalidInput on a character outside the alphabet

}  // namespace of
