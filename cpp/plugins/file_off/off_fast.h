#pragma once
// The body of an OFF file (the records after the header) parsed in
// parallel runs of whole lines, for files that write one record per line,
// as nearly all do. A counting pass numbers the records, so each run knows
// which of its lines are vertices and which are faces. Anything else (a
// record wrapped over lines, a bad number, an index out of range) makes it
// give up, and the reader parses the file front to back instead, which
// reports errors exactly as it always has.
#include <cmath>
#include <cstddef>
#include <optional>

#include "openflipper/types/face_clean.h"
#include "openflipper/types/mesh_arrays.h"

namespace of::io::off {

struct Layout {
    size_t nv = 0, nf = 0;
    bool normals = false, texcoords = false;
};

struct BodyResult {
    MeshArrays a;
    std::optional<FaceFacts> facts;  // of a's faces, when the runs know them
    size_t short_faces = 0;
    bool colors_over_one = false, face_colors_over_one = false;
};

// A record's trailing color (n = 3 or 4 values) as floats, a non-finite
// value as 0; over_one is set when a value exceeds 1 (a 0..255 color, which
// the reader scales once every record is read). Both parsers store with it.
inline void store_color(float* dst, const double* c, int n, bool& over_one) {
    for (int k = 0; k < n; ++k) {
        dst[k] = std::isfinite(c[k]) ? float(c[k]) : 0.0f;
        if (c[k] > 1.0) over_one = true;
    }
}

// Parses [body, end) (body is a line start) into out. Returns false, with
// out unspecified, when the body is not one record per line or has any
// error.
bool parse_body(const Layout& layout, const char* body, const char* end, BodyResult& out);

}  // namespace of::io::off
