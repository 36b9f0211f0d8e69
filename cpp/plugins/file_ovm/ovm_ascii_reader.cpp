#include <cctype>
#include <cmath>
#include <cstring>

#include "openflipper/core/errors.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_ovm/ovm_build.h"
#include "openflipper/plugins/file_ovm/ovm_io.h"
#include "openflipper/plugins/file_ovm/ovm_properties.h"
#include "openflipper/plugins/file_volume_common/number_block.h"

namespace of::io {

using namespace volume;

namespace {

constexpr NumberSyntax kSyntax{false, true};

std::string upper(std::string s) {
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

class OvmAsciiReader {
public:
    OvmAsciiReader(const InputFile& file, const std::string& path) : path_(path), cur_{path, file.data(), file.data(), file.end(), kSyntax} {}

    ovm::Parsed read() {
        cur_.skip_space();
        const char* first = cur_.p;
        const std::string magic = upper(cur_.word());
        if (magic != "OVM") cur_.fail_at(first, "not an OpenVolumeMesh file: it does not start with OVM");
        // "OVM ASCII", or a bare "OVM" line (NonManifold.ovm).
        const std::string rest = upper(cur_.rest_of_line());
        if (rest == "BINARY") cur_.fail_at(first, "the old 'OVM BINARY' format is not read (OpenVolumeMesh 3's .ovmb is)");
        vertices();
        edges();
        polygons("FACES", "faces", "half-edges", out_.face_offsets, out_.face_halfedges);
        polygons("POLYHEDRA", "polyhedra", "half-faces", out_.cell_offsets, out_.cell_halffaces);
        properties();
        return std::move(out_);
    }

private:
    int64_t section(const char* keyword) {
        cur_.skip_space();
        const char* at = cur_.p;
        const std::string w = upper(cur_.word());
        if (w != keyword) cur_.fail_at(at, std::string("expected the ") + keyword + " section, found " + quote_token(at, cur_.end));
        const int64_t n = cur_.integer("a count");
        if (n < 0) cur_.fail("negative count");
        cur_.next_line();
        return n;
    }
    std::pair<const char*, const char*> block() {
        cur_.skip_space();
        const char* b = cur_.p;
        const char* e = end_of_numbers(b, cur_.end, kSyntax);
        cur_.p = e;
        return {b, e};
    }
    template <class T>
    void expect(const NumberArray<T>& nums, size_t want, const char* name, const char* b, const char* e) {
        if (nums.size() != want)
            fail_at_line(path_, cur_.file_begin, nums.size() < want ? e : token_position(b, e, want, kSyntax),
                         std::string(name) + ": the count asks for " + std::to_string(want) + " numbers, the section holds " +
                             std::to_string(nums.size()));
    }

    void vertices() {
        const int64_t n = section("VERTICES");
        auto [b, e] = block();
        const auto nums = parse_reals(path_, cur_.file_begin, b, e, kSyntax);
        expect(nums, 3 * size_t(n), "Vertices", b, e);
        out_.points.assign(nums.begin(), nums.end());
    }

    void edges() {
        const int64_t n = section("EDGES");
        auto [b, e] = block();
        const auto nums = parse_integers(path_, cur_.file_begin, b, e, kSyntax);
        expect(nums, 2 * size_t(n), "Edges", b, e);
        const size_t nv = out_.points.size() / 3;
        out_.edges.resize(nums.size());
        for (size_t i = 0; i < nums.size(); ++i) {
            if (nums[i] < 0 || size_t(nums[i]) >= nv)
                fail_at_line(path_, cur_.file_begin, token_position(b, e, i, kSyntax),
                             "edge " + std::to_string(i / 2) + " uses vertex " + std::to_string(nums[i]) + ", but there are " +
                                 std::to_string(nv) + " vertices");
            out_.edges[i] = int32_t(nums[i]);
        }
    }

    void polygons(const char* keyword, const char* what, const char* items, IndexArray& offsets, IndexArray& values) {
        const int64_t n = section(keyword);
        auto [b, e] = block();
        const auto nums = parse_integers(path_, cur_.file_begin, b, e, kSyntax);
        offsets.assign(1, 0);
        values.clear();
        size_t i = 0;
        for (int64_t k = 0; k < n; ++k) {
            if (i >= nums.size())
                fail_at_line(path_, cur_.file_begin, e, std::string(what) + ": the count says " + std::to_string(n) + ", the section ends after " + std::to_string(k));
            const int64_t valence = nums[i++];
            if (valence < 0 || i + size_t(valence) > nums.size())
                fail_at_line(path_, cur_.file_begin, token_position(b, e, i - 1, kSyntax),
                             std::string(what) + ": entry " + std::to_string(k) + " lists " + std::to_string(valence) + " " + items + " past the section's end");
            for (int64_t j = 0; j < valence; ++j) {
                const int64_t h = nums[i++];
                if (h < 0 || h > std::numeric_limits<int32_t>::max())
                    fail_at_line(path_, cur_.file_begin, token_position(b, e, i - 1, kSyntax), std::string(what) + ": bad index " + std::to_string(h));
                values.push_back(int32_t(h));
            }
            offsets.push_back(int32_t(values.size()));
        }
        if (i != nums.size())
            fail_at_line(path_, cur_.file_begin, token_position(b, e, i, kSyntax),
                         std::string(what) + ": more numbers than its " + std::to_string(n) + " entries use");
    }

    void properties() {
        while (!cur_.at_end()) {
            const char* at = cur_.p;
            const std::string prefix = cur_.word();
            Entity entity;
            if (!ovm::ascii_entity(prefix, entity)) {
                if (skipping_) {  // data of a property type we could not read
                    cur_.next_line();
                    continue;
                }
                cur_.fail_at(at, "expected a property (VProp, EProp, ...), found " + quote_token(at, cur_.end));
            }
            skipping_ = false;
            const std::string type = cur_.word();
            std::string line = cur_.rest_of_line();
            const size_t q0 = line.find('"'), q1 = line.rfind('"');
            const std::string name = q0 != std::string::npos && q1 > q0 ? line.substr(q0 + 1, q1 - q0 - 1) : line;
            ovm::PropType t;
            auto [b, e] = block();
            if (!ovm::ascii_type(type, t)) {
                skipped_.push_back(prefix + " " + type + " \"" + name + "\"");
                skipping_ = true;
                continue;
            }
            ovm::Parsed::Prop prop{entity, name, type, t, {}, {}};
            if (t.dtype == DType::Float32 || t.dtype == DType::Float64)
                prop.reals = parse_reals(path_, cur_.file_begin, b, e, kSyntax);
            else
                prop.integers = parse_integers(path_, cur_.file_begin, b, e, kSyntax);
            prop.at = b;
            out_.props.push_back(std::move(prop));
        }
        out_.skipped = std::move(skipped_);
    }

    const std::string& path_;
    TextCursor cur_;
    ovm::Parsed out_;
    bool skipping_ = false;
    std::vector<std::string> skipped_;
};

}  // namespace

std::unique_ptr<DataObject> read_ovm(const std::string& path, const FileOptions&) {
    const InputFile file(path);
    ovm::Parsed parsed = OvmAsciiReader(file, path).read();
    return ovm::build(std::move(parsed), path, file.data());
}

}  // namespace of::io
