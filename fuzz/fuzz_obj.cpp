// libFuzzer target: the OBJ reader (plug-in file_obj).
#include "fuzz_reader.h"
#include "openflipper/plugins/file_obj/obj_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return of::fuzz::read_bytes(of::io::read_obj, data, size, of::fuzz::options_for(size));
}
