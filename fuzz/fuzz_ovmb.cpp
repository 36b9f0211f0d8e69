// libFuzzer target: the OpenVolumeMesh .ovmb reader (plug-in file_ovm).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_ovm/ovm_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_ovmb, data, size, of::fuzz::options_for(size));
}
