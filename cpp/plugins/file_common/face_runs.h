#pragma once
// Faces of a text mesh parsed in parallel runs of lines (OBJ, OFF): the
// file's face arrays are sized for triangles (3 corners per face line) and
// each run writes into its own slot of them, so a triangle mesh is parsed
// in place; a run whose faces do not fit (polygons) continues in a spill
// vector, and joining then gathers slots and spills in file order.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "openflipper/plugins/file_common/fresh_pages.h"
#include "openflipper/types/face_clean.h"
#include "openflipper/types/mesh_arrays.h"
#include "openflipper/types/parallel_chunks.h"

namespace of::io {

struct FaceRun {
    size_t lines = 0;   // face lines of this run (counting pass)
    size_t before = 0;  // face lines in the runs before it
    uint32_t* slot = nullptr;   // 3 * lines corners of the file's face_indices
    uint32_t* ends = nullptr;   // lines entries of its face_offsets: each face's end, as if all were triangles
    std::vector<uint32_t> spill;  // corners past the slot
    size_t corners = 0, faces = 0;  // kept so far
    bool repeats = false;  // a triangle uses a vertex twice (looked at while every face is a triangle)

    void push(uint32_t v) {
        if (corners < 3 * lines)
            slot[corners] = v;
        else
            spill.push_back(v);
        ++corners;
    }
    // Forgets the corners from `first` on (a face that is skipped).
    void drop_from(size_t first) {
        corners = first;
        spill.resize(first > 3 * lines ? first - 3 * lines : 0);
    }
    void end_face() {
        if (faces == lines) throw std::logic_error("text mesh reader: more faces than counted");
        if (corners == 3 * (faces + 1)) {  // every face has 3 or more corners: all so far are triangles
            const uint32_t* t = slot + 3 * faces;
            repeats |= (t[0] == t[1]) | (t[1] == t[2]) | (t[0] == t[2]);
        }
        ends[faces++] = uint32_t(3 * before + corners);
    }
};

// Sets each run's `before`, sizes a's face arrays for triangles and points
// each run at its slot.
inline void place_face_runs(std::vector<FaceRun>& runs, MeshArrays& a) {
    size_t total = 0;
    for (FaceRun& r : runs) r.before = total, total += r.lines;
    resize_fresh(a.face_indices, 3 * total);
    resize_fresh(a.face_offsets, total + 1);
    a.face_offsets[0] = 0;  // the runs write each face's end
    for (FaceRun& r : runs) {
        r.slot = a.face_indices.data() + 3 * r.before;
        r.ends = a.face_offsets.data() + 1 + r.before;
    }
}

// After every run has parsed: a's faces are in place when each run filled
// its slot with triangles exactly; otherwise they are gathered. Returns
// the faces' facts when they are in place (the readers check every index
// against the vertex count as they parse), else nothing: gathered faces
// are scanned at load.
inline std::optional<FaceFacts> join_face_runs(const std::vector<FaceRun>& runs, MeshArrays& a) {
    bool in_place = true, repeats = false;
    size_t corners = 0, faces = 0;
    for (const FaceRun& r : runs) {
        in_place &= r.faces == r.lines && r.corners == 3 * r.lines;
        repeats |= r.repeats;
        corners += r.corners, faces += r.faces;
    }
    if (faces == 0) {
        a.face_indices.clear();
        a.face_offsets.clear();
        return FaceFacts{true, false, true};
    }
    if (in_place) return FaceFacts{true, !repeats, true};
    IndexBuffer indices, offsets;
    indices.reserve(corners);
    offsets.reserve(faces + 1);
    offsets.push_back(0);
    for (const FaceRun& r : runs) {
        const uint32_t shift = uint32_t(indices.size()) - uint32_t(3 * r.before);  // wraps: added back below
        indices.insert(indices.end(), r.slot, r.slot + std::min(r.corners, 3 * r.lines));
        indices.insert(indices.end(), r.spill.begin(), r.spill.end());
        for (size_t f = 0; f < r.faces; ++f) offsets.push_back(r.ends[f] + shift);
    }
    a.face_indices = std::move(indices);
    a.face_offsets = std::move(offsets);
    return std::nullopt;
}

}  // namespace of::io
