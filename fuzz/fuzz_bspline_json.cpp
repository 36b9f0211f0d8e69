// libFuzzer target: the B-spline JSON reader (plug-in file_bspline_json).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_bspline_json/bspline_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes([](const std::string& path, const of::FileOptions&) { return of::io::read_bspline_json(path); }, data,
                                size, {});
}
