// OBJ in two parallel passes over runs of whole lines (text_chunks.h): the
// first counts v/vt/vn/f lines per run, the second parses each run knowing
// how many vertices precede it, writing its points straight into place;
// the runs' faces and attributes are then joined in file order.
#include <cmath>
#include <optional>

#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_common/face_runs.h"
#include "openflipper/plugins/file_common/fresh_pages.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_common/mesh_result.h"
#include "openflipper/plugins/file_common/text_chunks.h"
#include "openflipper/plugins/file_common/text_encoding.h"
#include "openflipper/plugins/file_obj/obj_chunk.h"
#include "openflipper/plugins/file_obj/obj_io.h"

namespace of::io {

namespace {

using obj::kConflict;
using obj::kUnset;

// Per-vertex attribute from per-corner indices, when every vertex uses one.
template <class T>
bool per_vertex(const std::vector<int32_t>& map, const std::vector<T>& values, int dim, std::vector<T>& out) {
    if (values.empty()) return false;
    for (int32_t m : map)
        if (m == kConflict) return false;
    out.assign(map.size() * size_t(dim), T(0));
    for (size_t v = 0; v < map.size(); ++v)
        if (map[v] >= 0)
            for (int k = 0; k < dim; ++k) out[v * size_t(dim) + size_t(k)] = values[size_t(map[v]) * size_t(dim) + size_t(k)];
    return true;
}

class ObjReader {
public:
    explicit ObjReader(const InputFile& f) : path_(f.path()), begin_(f.data()), end_(f.end()) {}

    // What the runs found of the faces (after parse).
    const std::optional<FaceFacts>& face_facts() const { return facts_; }
    size_t short_faces() const { return short_faces_; }

    MeshArrays parse() {
        const char* body = begin_ + check_text_encoding(path_, begin_, size_t(end_ - begin_));
        const std::vector<const char*> cuts = line_cuts(body, end_, text_chunk_count(size_t(end_ - body)));
        std::vector<obj::Chunk> chunks(cuts.size() - 1);
        run_chunks_in_order(chunks.size(), [&](size_t c) {
            chunks[c].begin = cuts[c];
            chunks[c].end = cuts[c + 1];
            chunks[c].lines = obj::count_lines(cuts[c], cuts[c + 1]);
        });
        obj::Counts total;
        for (obj::Chunk& c : chunks) c.before = total, total += c.lines;
        grow_points_fresh(a_.points, total.v);  // every vertex line writes its point
        face_runs_.resize(chunks.size());
        for (size_t c = 0; c < chunks.size(); ++c) face_runs_[c].lines = chunks[c].lines.f, chunks[c].faces = &face_runs_[c];
        place_face_runs(face_runs_, a_);
        if (total.vt) v_vt_.assign(total.v, kUnset);
        if (total.vn) v_vn_.assign(total.v, kUnset);
        const obj::Shared shared{path_, begin_, a_.points.data(), total.vt ? v_vt_.data() : nullptr,
                                 total.vn ? v_vn_.data() : nullptr};
        run_chunks_in_order(chunks.size(), [&](size_t c) { obj::parse_chunk(shared, chunks[c]); });
        join(chunks, total);
        return finish();
    }

private:
    void join(std::vector<obj::Chunk>& chunks, const obj::Counts& total) {
        join_run_values(chunks, &obj::Chunk::colors, 4, 1.0f, [](const obj::Chunk& c) { return c.lines.v; },
                        a_.vertex_colors);
        for (const obj::Chunk& c : chunks) {
            colors_over_one_ |= c.colors_over_one;
            vt_.insert(vt_.end(), c.vt.begin(), c.vt.end());
            vn_.insert(vn_.end(), c.vn.begin(), c.vn.end());
            short_faces_ += c.short_faces;
            if (!first_short_) first_short_ = c.first_short;
        }
        if (total.vt) {
            corner_vt_.reserve(a_.face_indices.size());  // an upper bound
            for (const obj::Chunk& c : chunks)
                if (c.tracking_vt)
                    corner_vt_.insert(corner_vt_.end(), c.corner_vt.begin(), c.corner_vt.end());
                else
                    corner_vt_.insert(corner_vt_.end(), c.faces->corners, kUnset);
        }
        facts_ = join_face_runs(face_runs_, a_);
    }

    MeshArrays finish() {
        if (colors_over_one_)  // 0..255 integers rather than 0..1
            for (size_t i = 0; i < a_.vertex_colors.size(); ++i)
                if (i % 4 != 3) a_.vertex_colors[i] /= 255.0f;
        // One vt per vertex: vertex texcoords; else per corner (a seam): the
        // mesh keeps them per halfedge, so the seam does not cut the surface.
        if (!v_vt_.empty() && !per_vertex(v_vt_, vt_, 2, a_.vertex_texcoords) && !vt_.empty()) {
            a_.corner_texcoords.assign(2 * corner_vt_.size(), 0.0f);
            for (size_t k = 0; k < corner_vt_.size(); ++k)
                if (corner_vt_[k] >= 0)
                    for (size_t i = 0; i < 2; ++i) a_.corner_texcoords[2 * k + i] = vt_[2 * size_t(corner_vt_[k]) + i];
        }
        if (!v_vn_.empty()) per_vertex(v_vn_, vn_, 3, a_.vertex_normals);
        if (short_faces_)
            Logger::instance().warning("file_obj", path_ + ":line " + std::to_string(line_number(begin_, first_short_)) +
                                                       ": " + std::to_string(short_faces_) +
                                                       " face(s) with fewer than 3 vertices skipped");
        return std::move(a_);
    }

    const std::string& path_;
    const char* begin_;
    const char* end_;
    MeshArrays a_;
    std::vector<FaceRun> face_runs_;
    std::optional<FaceFacts> facts_;
    std::vector<float> vt_;
    std::vector<double> vn_;
    std::vector<int32_t> v_vt_, v_vn_;  // per vertex: the one vt/vn it uses, kUnset or kConflict
    std::vector<int32_t> corner_vt_;    // per face corner: its vt, or kUnset
    bool colors_over_one_ = false;
    size_t short_faces_ = 0;
    const char* first_short_ = nullptr;
};

}  // namespace

std::unique_ptr<DataObject> read_obj(const std::string& path, const FileOptions& opts) {
    return read_file_mesh<ObjReader>(path, opts, "file_obj");
}

}  // namespace of::io
