#include <cstring>
#include <string_view>

#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/plugins/file_common/fresh_pages.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_common/mesh_result.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/text_encoding.h"
#include "openflipper/plugins/file_stl/stl_io.h"
#include "openflipper/plugins/file_stl/stl_weld.h"
#include "openflipper/types/parallel_chunks.h"

namespace of::io {

namespace {

constexpr size_t kHeader = 84, kFacet = 50;

// Both readers return whether a facet uses one point twice (see weld_corners).
bool read_binary(const InputFile& f, MeshArrays& a) {
    const uint32_t n = load_value<uint32_t>(f.data() + 80, false);
    if (uint64_t(n) * kFacet > f.size() - kHeader)
        fail_at_byte(f.path(), 80, "header declares " + std::to_string(n) + " triangles (" +
                                       std::to_string(kHeader + uint64_t(n) * kFacet) + " bytes) but the file has " +
                                       std::to_string(f.size()) + " bytes");
    return weld_binary_facets(f.data() + kHeader, n, a.points, a.face_indices);
}

class AsciiStl {
public:
    explicit AsciiStl(const InputFile& f) : path_(f.path()), begin_(f.data()), end_(f.end()) {}

    bool parse(MeshArrays& a) {
        p_ = begin_ + check_text_encoding(path_, begin_, size_t(end_ - begin_));
        std::vector<double> corners;
        corners.reserve(size_t(end_ - p_) / 25);  // a vertex line is at least "vertex 0 0 0\n"
        const char* facet = nullptr;
        size_t in_facet = 0;
        for (;;) {
            const std::string_view w = word();
            if (w.empty()) break;
            if (w == "vertex") {
                if (!facet) fail(w.data(), "vertex outside a facet");
                double v[3];
                for (double& c : v) {
                    p_ = skip_space(p_, end_);
                    const char* q = p_ < end_ ? parse_real(p_, end_, c) : nullptr;
                    if (!q) fail(p_, "invalid vertex coordinate " + quote_token(p_, end_));
                    p_ = q;
                }
                if (in_facet < 3) corners.insert(corners.end(), v, v + 3);  // extra corners (not STL) are ignored
                ++in_facet;
            } else if (w == "facet") {
                if (facet) fail(w.data(), "facet inside a facet (missing endfacet)");
                facet = w.data();
                in_facet = 0;
                rest_of_line();  // "normal nx ny nz" is recomputed
            } else if (w == "endfacet") {
                if (!facet) fail(w.data(), "endfacet without facet");
                if (in_facet < 3) fail(facet, "facet with " + std::to_string(in_facet) + " vertices");
                facet = nullptr;
            } else if (w == "solid" || w == "endsolid") {
                if (facet) fail(w.data(), std::string(w) + " inside a facet");
                rest_of_line();  // the solid's name
            } else if (w == "outer" || w == "loop" || w == "endloop") {
            } else {
                fail(w.data(), "unexpected " + quote_token(w.data(), end_));
            }
        }
        if (facet) fail(end_, "unexpected end of file inside a facet");
        return weld_corners(corners.data(), corners.size() / 3, a.points, a.face_indices);
    }

private:
    [[noreturn]] void fail(const char* at, const std::string& what) const { fail_at_line(path_, begin_, at, what); }
    std::string_view word() {
        p_ = skip_space(p_, end_);
        const char* s = p_;
        while (p_ < end_ && !is_space(*p_)) ++p_;
        return {s, size_t(p_ - s)};
    }
    void rest_of_line() {
        const void* nl = std::memchr(p_, '\n', size_t(end_ - p_));
        p_ = nl ? static_cast<const char*>(nl) + 1 : end_;
    }

    const std::string& path_;
    const char* begin_;
    const char* end_;
    const char* p_ = nullptr;
};

// A binary STL: a non-zero triangle count that fits the file, and
// triangle data that is not text.
bool binary_fits(const InputFile& f) {
    if (f.size() < kHeader) return false;
    const uint64_t n = load_value<uint32_t>(f.data() + 80, false);
    if (n == 0 || kHeader + n * kFacet > f.size()) return false;
    for (const char* p = f.data() + kHeader; p < f.data() + kHeader + n * kFacet; ++p)
        if ((unsigned char)*p < 9 || (unsigned char)*p > 126) return true;
    return false;
}

bool looks_ascii(const InputFile& f) {
    const char* p = skip_space(f.data(), f.end());
    if (size_t(f.end() - p) < 5 || std::memcmp(p, "solid", 5) != 0) return false;
    // Binary files may start with "solid" too: trust the size when it matches the count.
    if (f.size() >= kHeader && kHeader + uint64_t(load_value<uint32_t>(f.data() + 80, false)) * kFacet == f.size()) return false;
    return true;
}

// *repeats: whether a facet uses one point twice.
MeshArrays parse(const std::string& path, bool* repeats) {
    InputFile file(path);
    MeshArrays a;
    if (looks_ascii(file)) {
        try {
            *repeats = AsciiStl(file).parse(a);
            return a;
        } catch (const FileFormatError&) {
            // Some binary writers start the 80-byte header with "solid" and
            // append bytes after the triangles: read those as binary.
            if (!binary_fits(file)) throw;
            a = MeshArrays{};
        }
    }
    {
        if (file.size() < kHeader)
            fail_at_byte(path, file.size(), "too short for a binary STL (" + std::to_string(file.size()) +
                                                " bytes, the header alone is 84) and not ASCII STL");
        *repeats = read_binary(file, a);
    }
    return a;
}

}  // namespace

std::unique_ptr<DataObject> read_stl(const std::string& path, const FileOptions& opts) {
    bool repeats = false;
    MeshArrays a = parse(path, &repeats);  // the file's bytes are freed before the mesh is built
    if (a.face_indices.empty()) fail_file(path, "no triangles");
    const size_t n = a.face_indices.size() / 3;
    resize_fresh(a.face_offsets, n + 1);
    of::detail::parallel_chunks(n + 1, size_t(1) << 16, 2, [&](size_t, size_t b, size_t e) {
        for (size_t f = b; f < e; ++f) a.face_offsets[f] = uint32_t(3 * f);
    });
    // The weld's indices are in range by construction.
    return make_mesh_object(std::move(a), opts, path, "file_stl", FaceFacts{true, !repeats, true});
}

}  // namespace of::io
