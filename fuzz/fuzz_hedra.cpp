// libFuzzer target: the cinolib .hedra reader (plug-in file_hedra).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_hedra/hedra_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_hedra, data, size, of::fuzz::options_for(size));
}
