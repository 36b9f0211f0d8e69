#pragma once
// om_chunks_to_read: walks an OM file's chunks exactly as OpenMesh's OM
// reader will and returns the bytes to give that reader: the header and the
// chunks openflipper reads (vertex positions, normals, texture coordinates
// and colors, face colors, the topology chunks), each checked to have the
// dimensions its reader expects and its data inside the file. Other chunks
// OpenMesh knows (status, face normals, halfedge texture coordinates,
// custom properties) are left out. OpenMesh's reader trusts the file: Debian
// builds it with assertions, so a damaged chunk header would abort the
// process, and custom chunks create and fill properties of any registered
// type (found by fuzz/fuzz_om).
#include <string>

#include "openflipper/plugins/file_common/input_file.h"

namespace of::io {

// Throws FileFormatError naming the byte offset of the first bad chunk.
// f starts with a header check_header has accepted (at least 16 bytes).
std::string om_chunks_to_read(const InputFile& f);

}  // namespace of::io
