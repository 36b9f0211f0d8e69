// libFuzzer target: the PTS point-cloud reader (plug-in file_xyz).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_xyz/xyz_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_pts, data, size, {});
}
