// libFuzzer target: the OpenVolumeMesh .ovm reader (plug-in file_ovm).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_ovm/ovm_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_ovm, data, size, of::fuzz::options_for(size));
}
