// libFuzzer target: the legacy VTK reader (plug-in file_vtk).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_vtk/vtk_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_vtk, data, size, of::fuzz::options_for(size));
}
