#pragma once
// One run of whole OBJ lines parsed on its own (obj_reader.cpp runs several
// in parallel and joins them). A counting pass first gives every run the
// number of v/vt/vn lines before it, so relative indices, range checks and
// error messages are exactly those of a front-to-back parse.
#include <cstdint>
#include <string>
#include <vector>

#include "openflipper/plugins/file_common/face_runs.h"

namespace of::io::obj {

constexpr int32_t kUnset = -1;
constexpr int32_t kConflict = -2;

enum class Line { Other, V, VT, VN, F };

struct Counts {
    size_t v = 0, vt = 0, vn = 0, f = 0;
    void add(Line k);
    Counts& operator+=(const Counts& o);
};

// Lines of each kind in [begin, end) (begin a line start, end a line start
// or the end of the text), classified exactly as the parser reads them.
Counts count_lines(const char* begin, const char* end);

// What all runs share (written by one run each, or through atomics).
struct Shared {
    const std::string& path;
    const char* text;          // start of the file (line numbers count from here)
    double* points;            // 3 per vertex of the whole file
    int32_t* v_vt = nullptr;   // per vertex: its one vt, kUnset or kConflict (when the file has vt)
    int32_t* v_vn = nullptr;   // the same for vn
};

struct Chunk {
    const char* begin = nullptr;
    const char* end = nullptr;
    Counts lines;   // its lines of each kind (counting pass)
    Counts before;  // lines of each kind in the runs before it

    FaceRun* faces = nullptr;          // its faces (global vertex indices)
    std::vector<float> colors;         // empty or 4 per vertex of this run
    bool colors_over_one = false;
    std::vector<float> vt;             // 2 per vt line
    std::vector<double> vn;            // 3 per vn line
    std::vector<int32_t> corner_vt;    // per corner (aligned with indices) once the file has had a vt
    bool tracking_vt = false;
    size_t short_faces = 0;
    const char* first_short = nullptr;
};

// Parses chunk's lines; throws FileFormatError naming the line.
void parse_chunk(const Shared& shared, Chunk& chunk);

}  // namespace of::io::obj
