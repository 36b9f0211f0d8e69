// libFuzzer target: the STL reader (plug-in file_stl).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_stl/stl_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_stl, data, size, of::fuzz::options_for(size));
}
