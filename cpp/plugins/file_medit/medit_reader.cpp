#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>

#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_medit/medit_io.h"
#include "openflipper/plugins/file_volume_common/number_block.h"
#include "openflipper/plugins/file_volume_common/volume_result.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::io {

using namespace volume;
using volume::detail::parallel_for_each;

namespace {

constexpr NumberSyntax kSyntax{false, true};
constexpr const char* kPlugin = "file_medit";

struct ElementSection {
    const char* keyword;  // lower case
    const char* name;     // as the format spells it
    int corners;
    bool cell;            // a volume cell (else a surface element)
    CellType type;
};

constexpr ElementSection kSections[] = {
    {"triangles", "Triangles", 3, false, CellType::Tetrahedron},
    {"quadrilaterals", "Quadrilaterals", 4, false, CellType::Tetrahedron},
    {"tetrahedra", "Tetrahedra", 4, true, CellType::Tetrahedron},
    {"hexahedra", "Hexahedra", 8, true, CellType::Hexahedron},
    {"prisms", "Prisms", 6, true, CellType::Wedge},
    {"pyramids", "Pyramids", 5, true, CellType::Pyramid},
};

// A parsed element section, checked once the vertex count is known.
struct Parsed {
    const ElementSection* section;
    const char* begin;
    const char* end;
    NumberArray<int64_t> numbers;  // corners + ref per record
};

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

class MeditReader {
public:
    MeditReader(const InputFile& file, const std::string& path)
        : path_(path), cur_{path, file.data(), file.data(), file.end(), kSyntax} {}

    VolumeData read() {
        if (lower(cur_.word()) != "meshversionformatted")
            cur_.fail_at(cur_.file_begin, "not a Medit .mesh file: it does not start with MeshVersionFormatted");
        const int64_t version = cur_.integer("the format version after MeshVersionFormatted");
        if (version < 1 || version > 4) d_.warnings.push_back("unusual MeshVersionFormatted " + std::to_string(version));
        bool have_vertices = false;
        while (!cur_.at_end()) {
            const char* at = cur_.p;
            const std::string kw = lower(cur_.word());
            if (kw == "end") break;
            if (kw == "dimension") {
                dim_ = cur_.integer("the dimension");
                if (dim_ != 2 && dim_ != 3) cur_.fail("Dimension must be 2 or 3, not " + std::to_string(dim_));
            } else if (kw == "vertices") {
                if (have_vertices) cur_.fail_at(at, "a second Vertices section");
                read_vertices();
                have_vertices = true;
            } else if (const ElementSection* s = section(kw)) {
                read_elements(*s);
            } else {
                skip_section(kw.empty() ? std::string("?") : std::string(at, cur_.p));
            }
        }
        if (!have_vertices) cur_.fail_at(cur_.file_begin, "no Vertices section");
        for (Parsed& p : parsed_) finish_elements(p);
        if (!skipped_.empty()) d_.warnings.push_back("skipped " + skipped_);
        return std::move(d_);
    }

private:
    static const ElementSection* section(const std::string& kw) {
        for (const auto& s : kSections)
            if (kw == s.keyword) return &s;
        return nullptr;
    }

    // The count after a keyword and the numbers that follow it, up to the next keyword.
    std::pair<const char*, const char*> counted_block(const std::string& name, int64_t& n) {
        n = cur_.integer(("the number of " + name).c_str());
        if (n < 0) cur_.fail(name + ": negative count " + std::to_string(n));
        cur_.next_line();
        const char* b = cur_.p;
        const char* e = end_of_numbers(b, cur_.end, kSyntax);
        cur_.p = e;
        return {b, e};
    }

    template <class T>
    void expect(const NumberArray<T>& nums, size_t want, const std::string& name, int64_t n, size_t per, const char* b,
                const char* e) {
        if (nums.size() < want)
            fail_at_line(path_, cur_.file_begin, e,
                         name + ": the count says " + std::to_string(n) + " records of " + std::to_string(per) +
                             " numbers, but the section holds " + std::to_string(nums.size()) + " numbers");
        if (nums.size() > want)
            fail_at_line(path_, cur_.file_begin, token_position(b, e, want, kSyntax),
                         name + ": more numbers than the count of " + std::to_string(n) + " records says");
    }

    void read_vertices() {
        int64_t n = 0;
        auto [b, e] = counted_block("Vertices", n);
        const NumberArray<double> nums = parse_reals(path_, cur_.file_begin, b, e, kSyntax);
        const size_t per = size_t(dim_) + 1;
        expect(nums, size_t(n) * per, "Vertices", n, per, b, e);
        d_.points.resize(3 * size_t(n));
        Property& ref = d_.properties.add(Entity::Vertex, "medit:ref", DType::Int32, 1, size_t(n));
        int32_t* refs = ref.as<int32_t>();
        std::atomic<size_t> bad{size_t(n)};
        parallel_for_each(size_t(n), [&](size_t i) {
            const double* r = &nums[i * per];
            d_.points[3 * i] = r[0], d_.points[3 * i + 1] = r[1], d_.points[3 * i + 2] = dim_ == 3 ? r[2] : 0.0;
            const double x = r[per - 1];
            if (x != std::floor(x) || std::fabs(x) > 2147483647.0) {
                size_t cur = bad.load();
                while (i < cur && !bad.compare_exchange_weak(cur, i)) {
                }
            }
            refs[i] = int32_t(x);
        });
        if (const size_t i = bad.load(); i < size_t(n))
            fail_at_line(path_, cur_.file_begin, token_position(b, e, i * per + per - 1, kSyntax),
                         "Vertices: vertex " + std::to_string(i + 1) + " has the reference " + quote_token(token_position(b, e, i * per + per - 1, kSyntax), e) +
                             " (references are integers)");
    }

    void read_elements(const ElementSection& s) {
        int64_t n = 0;
        auto [b, e] = counted_block(s.name, n);
        Parsed p{&s, b, e, parse_integers(path_, cur_.file_begin, b, e, kSyntax)};
        const size_t per = size_t(s.corners) + 1;
        expect(p.numbers, size_t(n) * per, s.name, n, per, b, e);
        parsed_.push_back(std::move(p));
    }

    void finish_elements(Parsed& p) {
        const ElementSection& s = *p.section;
        const size_t per = size_t(s.corners) + 1, n = p.numbers.size() / per, nv = d_.n_vertices();
        IndexArray vertices(n * size_t(s.corners));
        std::vector<int32_t> refs(n);
        std::atomic<size_t> bad{p.numbers.size()};
        parallel_for_each(n, [&](size_t r) {
            for (size_t k = 0; k < size_t(s.corners); ++k) {
                const int64_t v = p.numbers[r * per + k];
                if (v < 1 || size_t(v) > nv) {
                    size_t cur = bad.load();
                    while (r * per + k < cur && !bad.compare_exchange_weak(cur, r * per + k)) {
                    }
                }
                vertices[r * size_t(s.corners) + k] = int32_t(v - 1);
            }
            refs[r] = int32_t(p.numbers[r * per + per - 1]);
        });
        if (const size_t i = bad.load(); i < p.numbers.size())
            fail_at_line(path_, cur_.file_begin, token_position(p.begin, p.end, i, kSyntax),
                         std::string(s.name) + ": element " + std::to_string(i / per + 1) + " uses vertex " +
                             std::to_string(p.numbers[i]) + ", but the file has " + std::to_string(nv) +
                             " vertices (numbered from 1)");
        if (s.cell) {
            CellBlock& block = d_.block(s.type);
            block.vertices.insert(block.vertices.end(), vertices.begin(), vertices.end());
            cell_refs_.insert(cell_refs_.end(), refs.begin(), refs.end());
        } else {
            for (size_t r = 0; r < n; ++r) {
                d_.surface.vertices.insert(d_.surface.vertices.end(), vertices.begin() + std::ptrdiff_t(r * size_t(s.corners)),
                                           vertices.begin() + std::ptrdiff_t((r + 1) * size_t(s.corners)));
                d_.surface.offsets.push_back(int32_t(d_.surface.vertices.size()));
            }
            surface_refs_.insert(surface_refs_.end(), refs.begin(), refs.end());
        }
        store_refs();
    }

    void store_refs() {
        if (!cell_refs_.empty())
            d_.properties.add(Entity::Cell, "medit:ref", NdArray::copy_of(cell_refs_.data(), {int64_t(cell_refs_.size())}));
        if (!surface_refs_.empty())
            d_.properties.add(Entity::SurfaceElement, "medit:ref",
                              NdArray::copy_of(surface_refs_.data(), {int64_t(surface_refs_.size())}));
    }

    void skip_section(const std::string& name) {
        cur_.skip_space();
        const char* q = cur_.p;
        if (q < cur_.end && (std::isdigit(static_cast<unsigned char>(*q)) != 0)) {
            int64_t n = 0;
            auto [b, e] = counted_block(name, n);
            (void)b, (void)e;
            if (n > 0) skipped_ += (skipped_.empty() ? "" : ", ") + name + " (" + std::to_string(n) + ")";
        } else {
            skipped_ += (skipped_.empty() ? "" : ", ") + name;
        }
    }

    const std::string& path_;
    TextCursor cur_;
    VolumeData d_;
    int64_t dim_ = 3;
    std::vector<Parsed> parsed_;
    std::vector<int32_t> cell_refs_, surface_refs_;
    std::string skipped_;
};

}  // namespace

std::unique_ptr<DataObject> read_medit(const std::string& path, const FileOptions&) {
    VolumeData d;
    {
        const InputFile file(path);
        d = MeditReader(file, path).read();
    }
    return make_volume_object(std::move(d), path, kPlugin);
}

}  // namespace of::io
