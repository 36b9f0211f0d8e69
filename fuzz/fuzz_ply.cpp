// libFuzzer target: the PLY reader (plug-in file_ply), meshes and point
// clouds (a PLY without faces is a point cloud; some sizes also ask for one).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_ply/ply_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_ply, data, size, of::fuzz::options_for(size, true));
}
