// libFuzzer target: the Gmsh .msh reader (plug-in file_gmsh).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_gmsh/msh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_msh, data, size, of::fuzz::options_for(size));
}
