// libFuzzer target: the OM reader (plug-in file_om).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_om/om_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_om, data, size, of::fuzz::options_for(size));
}
