// libFuzzer target: the Medit .mesh reader (plug-in file_medit).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_medit/medit_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_medit, data, size, of::fuzz::options_for(size));
}
