#include <algorithm>
#include <cmath>
#include <cstring>

#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_common/number_parse.h"
#include "openflipper/plugins/file_common/text_encoding.h"
#include "openflipper/plugins/file_xyz/xyz_io.h"
#include "openflipper/types/point_cloud.h"

namespace of::io {

namespace {

enum class Dialect { Xyz, Pts };

// Column layouts once the first point line is seen.
struct Layout {
    int columns = 0;
    int normals = -1;  // first column of nx ny nz, or -1
    int colors = -1;   // first column of r g b (0..255), or -1
    int extra = -1;    // XYZ: first of 3 columns that are normals or colors, decided at the end
};

class PointParser {
public:
    PointParser(const InputFile& f, Dialect d) : path_(f.path()), begin_(f.data()), end_(f.end()), dialect_(d) {}

    std::unique_ptr<PointCloudObject> parse() {
        auto pc = std::make_unique<PointCloudObject>();
        const char* p = begin_ + check_text_encoding(path_, begin_, size_t(end_ - begin_));
        double v[16];
        while (p < end_) {
            const char* eol = static_cast<const char*>(std::memchr(p, '\n', size_t(end_ - p)));
            if (!eol) eol = end_;
            const char* start = skip_blanks(p, eol);
            p = eol < end_ ? eol + 1 : end_;
            int n = 0;
            unsigned int_columns = 0;  // bit k: column k is written as an integer
            for (const char* q = start;;) {
                q = skip_blanks(q, eol);
                if (q >= eol || *q == '#') break;
                if (n == 16) fail(q, "too many columns (more than 16)");
                const char* r = parse_real(q, eol, v[n]);
                if (!r) fail(q, "invalid number " + quote_token(q, eol));
                bool integer = true;
                for (const char* c = q; c < r; ++c)
                    if (*c == '.' || *c == 'e' || *c == 'E' || *c == 'n' || *c == 'i') integer = false;
                if (integer) int_columns |= 1u << n;
                q = r;
                ++n;
            }
            if (n == 0) continue;
            if (n == 1 && dialect_ == Dialect::Pts && (int_columns & 1u)) continue;  // a block's point count
            if (layout_.columns == 0) layout_ = choose(start, n);
            if (n != layout_.columns)
                fail(start, std::to_string(n) + " columns where the first point had " + std::to_string(layout_.columns));
            store(*pc, v, ((int_columns >> (layout_.extra < 0 ? 0 : layout_.extra)) & 7u) == 7u);
        }
        if (pc->size() == 0) fail_file(path_, "no points");
        if (layout_.extra >= 0) decide_extra(*pc);
        pc->selection().assign(pc->size(), 0);
        return pc;
    }

private:
    [[noreturn]] void fail(const char* at, const std::string& what) const { fail_at_line(path_, begin_, at, what); }

    Layout choose(const char* at, int n) const {
        Layout l;
        l.columns = n;
        if (n < 3) fail(at, "a point needs 3 coordinates, found " + std::to_string(n));
        if (dialect_ == Dialect::Xyz) {
            if (n >= 6) l.extra = 3;
        } else {
            if (n == 6) l.colors = 3;       // x y z r g b
            if (n >= 7) l.colors = 4;       // x y z intensity r g b
        }
        return l;
    }

    void store(PointCloudObject& pc, const double* v, bool integers) {
        pc.positions().insert(pc.positions().end(), v, v + 3);
        if (layout_.extra >= 0) {
            extra_.insert(extra_.end(), v + layout_.extra, v + layout_.extra + 3);
            extra_integers_ &= integers;
        }
        if (layout_.normals >= 0) pc.normals().insert(pc.normals().end(), v + layout_.normals, v + layout_.normals + 3);
        if (layout_.colors >= 0) {
            for (int k = 0; k < 3; ++k) {
                const double c = v[layout_.colors + k];
                pc.colors().push_back(std::isfinite(c) ? float(c / 255.0) : 0.0f);
            }
            pc.colors().push_back(1.0f);
        }
    }

    // Three extra XYZ columns are colors when every one is an integer and
    // some exceed 1 (0..255); otherwise they are normals.
    void decide_extra(PointCloudObject& pc) {
        double max = 0;
        for (double e : extra_) max = std::max(max, e);
        if (extra_integers_ && max > 1.0) {
            pc.colors().resize(4 * pc.size());
            for (size_t i = 0; i < pc.size(); ++i) {
                for (int k = 0; k < 3; ++k) pc.colors()[4 * i + size_t(k)] = float(extra_[3 * i + size_t(k)] / 255.0);
                pc.colors()[4 * i + 3] = 1.0f;
            }
        } else {
            pc.normals() = std::move(extra_);
        }
    }

    const std::string& path_;
    const char* begin_;
    const char* end_;
    Dialect dialect_;
    Layout layout_;
    std::vector<double> extra_;
    bool extra_integers_ = true;
};

}  // namespace

std::unique_ptr<DataObject> read_xyz(const std::string& path, const FileOptions&) {
    InputFile file(path);
    return PointParser(file, Dialect::Xyz).parse();
}

std::unique_ptr<DataObject> read_pts(const std::string& path, const FileOptions&) {
    InputFile file(path);
    return PointParser(file, Dialect::Pts).parse();
}

}  // namespace of::io
