// libFuzzer target: the Abaqus .inp reader (plug-in file_abaqus).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_abaqus/abaqus_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_inp, data, size, of::fuzz::options_for(size));
}
