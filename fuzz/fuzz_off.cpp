// libFuzzer target: the OFF reader (plug-in file_off).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_off/off_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_off, data, size, of::fuzz::options_for(size));
}
