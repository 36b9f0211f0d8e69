#include "openflipper/plugins/file_bezier_patches/bezier_patches.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "openflipper/core/errors.h"
#include "openflipper/core/loaded_group.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/types/bspline_objects.h"

namespace of::io {

namespace {

constexpr int64_t kMaxCount = 10'000'000;

struct Cursor {
    const char* begin;
    const char* p;
    const char* end;
    const std::string& path;

    [[noreturn]] void fail(const std::string& what) const { fail_at_line(path, begin, p, what); }
    void skip_blank() {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
    }
    // Spaces and at most one comma between the numbers of a line.
    void skip_separator() {
        while (p < end && (*p == ' ' || *p == '\t')) ++p;
        if (p < end && *p == ',') ++p;
        while (p < end && (*p == ' ' || *p == '\t')) ++p;
    }
    int64_t integer(const char* what) {
        skip_blank();
        int64_t v = 0;
        const char* q = p < end ? parse_int(p, end, v) : nullptr;
        if (!q) fail(std::string("expected ") + what + ", got " + (p < end ? quote_token(p, end) : "the end of the file"));
        p = q;
        return v;
    }
    double real(const char* what) {
        skip_blank();
        double v = 0;
        const char* q = p < end ? parse_real(p, end, v) : nullptr;
        if (!q) fail(std::string("expected ") + what + ", got " + (p < end ? quote_token(p, end) : "the end of the file"));
        p = q;
        return v;
    }
    // A count of items that take at least min_chars characters each: no
    // more than the rest of the file can hold.
    int64_t count(const char* what, int64_t min_chars) {
        int64_t n = integer(what);
        const int64_t room = std::min<int64_t>(kMaxCount, int64_t(end - p) / min_chars);
        if (n < 1 || n > room)
            fail(std::string(what) + " " + std::to_string(n) + " is not in 1.." + std::to_string(room) + " (what the file can hold)");
        return n;
    }
};

}  // namespace

std::unique_ptr<DataObject> parse_bezier_patches(std::string_view text, const std::string& path) {
    Cursor c{text.data(), text.data(), text.data() + text.size(), path};
    const int64_t n_patches = c.count("a patch count", 31);  // "1,2,...,16" is at least 31 characters
    std::vector<std::array<int64_t, 16>> patches(static_cast<size_t>(n_patches));
    std::vector<const char*> patch_at(static_cast<size_t>(n_patches));
    for (auto& patch : patches) {
        c.skip_blank();
        patch_at[size_t(&patch - patches.data())] = c.p;
        for (int k = 0; k < 16; ++k) {
            if (k) c.skip_separator();
            patch[size_t(k)] = c.integer("a control point index (16 per patch)");
        }
    }
    const int64_t n_vertices = c.count("a vertex count", 5);  // "0,0,0"
    std::vector<double> vertices;
    vertices.reserve(size_t(n_vertices) * 3);
    for (int64_t v = 0; v < n_vertices; ++v)
        for (int k = 0; k < 3; ++k) {
            if (k) c.skip_separator();
            vertices.push_back(c.real("a coordinate (x,y,z per vertex)"));
        }
    c.skip_blank();
    if (c.p != c.end) c.fail("unexpected text after the " + std::to_string(n_vertices) + " vertices: " + quote_token(c.p, c.end));
    auto group = std::make_unique<LoadedGroup>();
    const std::string stem = std::filesystem::path(path).filename().string();
    for (size_t i = 0; i < patches.size(); ++i) {
        BSplineSurface s;
        s.degree_u = s.degree_v = 3;
        s.knots_u = s.knots_v = {0, 0, 0, 0, 1, 1, 1, 1};
        s.n_u = s.n_v = 4;
        for (int64_t index : patches[i]) {
            if (index < 1 || index > n_vertices) {
                c.p = patch_at[i];
                c.fail("patch " + std::to_string(i + 1) + " uses the vertex " + std::to_string(index) + "; the file has 1.." +
                       std::to_string(n_vertices));
            }
            s.points.insert(s.points.end(), &vertices[size_t(index - 1) * 3], &vertices[size_t(index - 1) * 3] + 3);
        }
        try {
            auto obj = std::make_unique<BSplineSurfaceObject>(std::move(s));
            obj->set_name(stem + " patch " + std::to_string(i + 1));
            group->members.push_back(std::move(obj));
        } catch (const InvalidInput& e) {
            c.p = patch_at[i];
            c.fail("patch " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    return group;
}

std::unique_ptr<DataObject> read_bezier_patches(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileFormatError(path, "", "cannot open the file");
    std::ostringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    if (!looks_like_bezier_patches(std::string_view(text).substr(0, 4096)))
        throw FileFormatError(path, "", "no reader recognizes this file: it has no known extension and does not start like a "
                                        "Bezier patch file (a patch count line, then 16 comma-separated indices per patch)");
    return parse_bezier_patches(text, path);
}

bool looks_like_bezier_patches(std::string_view head) {
    size_t i = 0;
    auto blank = [&] {
        while (i < head.size() && (head[i] == ' ' || head[i] == '\t' || head[i] == '\r')) ++i;
    };
    auto digits = [&] {
        size_t start = i;
        while (i < head.size() && head[i] >= '0' && head[i] <= '9') ++i;
        return i > start;
    };
    blank();
    if (!digits()) return false;
    blank();
    if (i >= head.size() || head[i] != '\n') return false;
    ++i;
    for (int k = 0; k < 16; ++k) {
        blank();
        if (!digits()) return false;
        blank();
        if (k < 15) {
            if (i >= head.size() || head[i] != ',') return false;
            ++i;
        }
    }
    return i < head.size() && head[i] == '\n';
}

}  // namespace of::io
