// libFuzzer target: the Newell Bezier patch reader (plug-in file_bezier_patches).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_bezier_patches/bezier_patches.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes([](const std::string& path, const of::FileOptions&) { return of::io::read_bezier_patches(path); }, data,
                                size, {});
}
