// libFuzzer target: the BVH motion-capture reader (plug-in file_bvh).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_bvh/bvh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_bvh, data, size, {});
}
