#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstring>

#include "openflipper/plugins/file_common/binary_reader.h"
#include "openflipper/plugins/file_common/location.h"
#include "openflipper/plugins/file_common/input_file.h"
#include "openflipper/plugins/file_volume_common/number_block.h"
#include "openflipper/plugins/file_volume_common/volume_result.h"
#include "openflipper/plugins/file_vtk/vtk_io.h"
#include "openflipper/plugins/file_vtk/vtk_types.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::io {

using namespace volume;
using volume::detail::parallel_for_each;

namespace {

constexpr const char* kPlugin = "file_vtk";

std::string upper(std::string s) {
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// Values of a data block, whatever their type in the file.
struct Values {
    DType dtype = DType::Float64;
    NumberArray<double> reals;     // float types
    NumberArray<int64_t> integers; // integer types (and bits)
    size_t size() const { return dtype == DType::Float32 || dtype == DType::Float64 ? reals.size() : integers.size(); }
    double real(size_t i) const { return reals.empty() ? double(integers[i]) : reals[i]; }
    int64_t integer(size_t i) const { return integers.empty() ? int64_t(reals[i]) : integers[i]; }
};

// Where each VTK cell went: a cell, a surface element or nowhere.
struct CellSlot {
    int8_t kind;  // 3 cell, 2 surface element, -1 dropped
    int32_t index;
};

class VtkReader {
    struct Pending {  // a data array, stored once the cells are known
        std::string name;
        bool points;
        size_t comps;
        Values values;
    };

public:
    VtkReader(const InputFile& file, const std::string& path)
        : path_(path), cur_{path, file.data(), file.data(), file.end()} {}

    VolumeData read() {
        header();
        while (!cur_.at_end()) {
            const char* at = cur_.p;
            const std::string kw = upper(cur_.word());
            if (kw == "DATASET") {
                const std::string type = upper(cur_.word());
                if (type != "UNSTRUCTURED_GRID")
                    cur_.fail_at(at, "DATASET " + type + " is not read (only UNSTRUCTURED_GRID holds volume cells)");
                cur_.next_line();
            } else if (kw == "POINTS") {
                points();
            } else if (kw == "CELLS") {
                cells();
            } else if (kw == "CELL_TYPES") {
                cell_types();
            } else if (kw == "POINT_DATA" || kw == "CELL_DATA") {
                on_points_ = kw == "POINT_DATA";
                attribute_count_ = size_t(cur_.integer("the number of data values"));
                cur_.next_line();
            } else if (kw == "SCALARS" || kw == "VECTORS" || kw == "NORMALS" || kw == "TENSORS" ||
                       kw == "TEXTURE_COORDINATES" || kw == "COLOR_SCALARS") {
                attribute(kw, at);
            } else if (kw == "FIELD") {
                field();
            } else if (kw == "LOOKUP_TABLE") {
                cur_.word();
                const int64_t n = cur_.integer("the lookup table size");
                cur_.next_line();
                skip_values(binary_ ? "unsigned_char" : "float", 4 * size_t(n));
            } else if (kw == "METADATA") {
                metadata();
            } else {
                cur_.fail_at(at, "unexpected " + quote_token(at, cur_.end) + " (a legacy VTK keyword was expected)");
            }
        }
        finish();
        return std::move(d_);
    }

private:
    void header() {
        const std::string first = cur_.rest_of_line();
        if (first.rfind("# vtk DataFile Version", 0) != 0 && first.rfind("# vtk DataFile", 0) != 0)
            cur_.fail_at(cur_.file_begin, "not a legacy VTK file: the first line is not '# vtk DataFile Version x.x'");
        version5_ = first.find("Version 5") != std::string::npos;
        cur_.rest_of_line();  // title
        const std::string format = upper(cur_.rest_of_line());
        if (format == "BINARY")
            binary_ = true;
        else if (format != "ASCII")
            cur_.fail("the third line must be ASCII or BINARY, not '" + format.substr(0, 40) + "'");
    }

    // n values of a (legacy) type at the cursor, which is at the start of their data.
    Values values(const std::string& type, size_t n, const char* what) {
        Values v;
        size_t bytes = 0;
        if (!vtk::parse_data_type(type, v.dtype, bytes)) cur_.fail("unknown data type '" + type + "' for " + what);
        const bool real = v.dtype == DType::Float32 || v.dtype == DType::Float64;
        if (!binary_) {
            cur_.skip_space();
            const char* b = cur_.p;
            const char* e = end_of_numbers(b, cur_.end);
            if (real)
                v.reals = parse_reals(path_, cur_.file_begin, b, e);
            else
                v.integers = parse_integers(path_, cur_.file_begin, b, e);
            if (v.size() != n)
                fail_at_line(path_, cur_.file_begin, v.size() < n ? e : token_position(b, e, n),
                             std::string(what) + ": expected " + std::to_string(n) + " values, found " + std::to_string(v.size()));
            cur_.p = e;
            return v;
        }
        const bool is_signed = type.rfind("unsigned", 0) != 0 && type != "vtktypeuint64";
        if (v.dtype == DType::Bool) {  // bits, packed 8 per byte
            BinaryReader r(cur_.file_begin, cur_.p, cur_.end, path_, true);
            r.need((n + 7) / 8, what);
            v.integers.resize(n);
            for (size_t i = 0; i < n; ++i) v.integers[i] = (uint8_t(r.pos()[i / 8]) >> (7 - i % 8)) & 1;
            cur_.p += (n + 7) / 8;
        } else {
            BinaryReader r(cur_.file_begin, cur_.p, cur_.end, path_, true);
            if (n > r.remaining() / bytes) r.fail(std::string(what) + ": " + std::to_string(n) + " values need more bytes than the file has");
            const char* p = r.pos();
            if (real) {
                v.reals.resize(n);
                parallel_for_each(n, [&](size_t i) {
                    v.reals[i] = bytes == 4 ? double(load_value<float>(p + 4 * i, true)) : load_value<double>(p + 8 * i, true);
                });
            } else {
                v.integers.resize(n);
                parallel_for_each(n, [&](size_t i) {
                    const char* q = p + bytes * i;
                    int64_t x = 0;
                    switch (bytes) {
                        case 1: x = is_signed ? int64_t(int8_t(*q)) : int64_t(uint8_t(*q)); break;
                        case 2: x = is_signed ? int64_t(load_value<int16_t>(q, true)) : int64_t(load_value<uint16_t>(q, true)); break;
                        case 4: x = is_signed ? int64_t(load_value<int32_t>(q, true)) : int64_t(load_value<uint32_t>(q, true)); break;
                        default: x = load_value<int64_t>(q, true); break;
                    }
                    v.integers[i] = x;
                });
            }
            cur_.p = p + bytes * n;
        }
        return v;
    }

    void skip_values(const std::string& type, size_t n) { values(type, n, "lookup table"); }

    void points() {
        const int64_t n = cur_.integer("the number of points");
        const std::string type = cur_.word();
        cur_.next_line();
        if (n < 0) cur_.fail("negative point count");
        const Values v = values(type, 3 * size_t(n), "POINTS");
        d_.points.resize(3 * size_t(n));
        parallel_for_each(3 * size_t(n), [&](size_t i) { d_.points[i] = v.real(i); });
        n_points_ = size_t(n);
        have_points_ = true;
    }

    void cells() {
        const int64_t a = cur_.integer("the number of cells");
        const int64_t b = cur_.integer("the size of the cell list");
        cur_.next_line();
        if (a < 0 || b < 0) cur_.fail("negative cell counts");
        if (version5_) {
            // CELLS n_offsets n_connectivity, then OFFSETS type and CONNECTIVITY type blocks.
            if (upper(cur_.word()) != "OFFSETS") cur_.fail("expected OFFSETS (VTK 5.x cells)");
            const std::string ot = cur_.word();
            cur_.next_line();
            const Values offs = values(ot, size_t(a), "OFFSETS");
            if (upper(cur_.word()) != "CONNECTIVITY") cur_.fail("expected CONNECTIVITY (VTK 5.x cells)");
            const std::string ct = cur_.word();
            cur_.next_line();
            const Values conn = values(ct, size_t(b), "CONNECTIVITY");
            n_cells_ = a > 0 ? size_t(a) - 1 : 0;
            offsets_.resize(n_cells_ + 1);
            for (size_t i = 0; i <= n_cells_; ++i) offsets_[i] = offs.integer(i);
            connectivity_.resize(conn.size());
            for (size_t i = 0; i < conn.size(); ++i) connectivity_[i] = conn.integer(i);
            for (size_t i = 0; i < n_cells_; ++i)
                if (offsets_[i] < 0 || offsets_[i] > offsets_[i + 1] || size_t(offsets_[i + 1]) > connectivity_.size())
                    cur_.fail("OFFSETS: entry " + std::to_string(i + 1) + " is out of order or past CONNECTIVITY");
            return;
        }
        const char* data_at = cur_.p;
        Values v = values("int", size_t(b), "CELLS");
        n_cells_ = size_t(a);
        // The common layout: every cell with the same point count, read in parallel.
        if (n_cells_ && v.size() % n_cells_ == 0 && v.integer(0) + 1 == int64_t(v.size() / n_cells_)) {
            const size_t stride = v.size() / n_cells_;
            std::atomic<bool> same{true};
            parallel_for_each(n_cells_, [&](size_t c) {
                if (v.integers[c * stride] != int64_t(stride - 1)) same.store(false, std::memory_order_relaxed);
            });
            if (same.load()) {
                uniform_stride_ = stride;
                cell_ints_ = std::move(v.integers);
                return;
            }
        }
        offsets_.resize(n_cells_ + 1);
        connectivity_.reserve(size_t(b) - std::min(size_t(b), n_cells_));
        size_t i = 0;
        offsets_[0] = 0;
        for (size_t c = 0; c < n_cells_; ++c) {
            if (i >= v.size()) fail_cells(data_at, i, "CELLS: the list ends after " + std::to_string(c) + " of " + std::to_string(n_cells_) + " cells");
            const int64_t k = v.integer(i++);
            if (k < 0 || i + size_t(k) > v.size())
                fail_cells(data_at, i - 1, "CELLS: cell " + std::to_string(c) + " claims " + std::to_string(k) + " points, past the list's end");
            for (int64_t j = 0; j < k; ++j) connectivity_.push_back(v.integer(i++));
            offsets_[c + 1] = int64_t(connectivity_.size());
        }
        if (i != v.size()) fail_cells(data_at, i, "CELLS: the list holds more numbers than its " + std::to_string(n_cells_) + " cells use");
    }

    // Cell c's point count and points.
    size_t cell_size(size_t c) const { return uniform_stride_ ? uniform_stride_ - 1 : size_t(offsets_[c + 1] - offsets_[c]); }
    const int64_t* cell_points(size_t c) const {
        return uniform_stride_ ? &cell_ints_[c * uniform_stride_ + 1] : &connectivity_[size_t(offsets_[c])];
    }

    // All cells one volume type: one parallel pass. Returns false when they are not.
    bool uniform_cells() {
        if (!uniform_stride_ || n_cells_ == 0) return false;
        const vtk::VtkCellType* t = vtk::cell_type(int(types_[0]));
        if (!t || t->dim != 3 || size_t(t->nodes) != uniform_stride_ - 1) return false;
        std::atomic<bool> ok{true};
        parallel_for_each(n_cells_, [&](size_t c) {
            if (types_[c] != types_[0]) ok.store(false, std::memory_order_relaxed);
            const int64_t* v = cell_points(c);
            for (int j = 0; j < t->corners; ++j)
                if (v[j] < 0 || size_t(v[j]) >= n_points_) ok.store(false, std::memory_order_relaxed);
        });
        if (!ok.load()) return false;
        CellBlock& blk = d_.block(t->cell);
        const size_t k = size_t(t->corners);
        blk.vertices.resize(n_cells_ * k);
        parallel_for_each(n_cells_, [&](size_t c) {
            const int64_t* v = cell_points(c);
            for (size_t j = 0; j < k; ++j) blk.vertices[c * k + j] = int32_t(v[t->cell == CellType::Wedge ? size_t(vtk::kWedgeOrder[j]) : j]);
        });
        slots_.resize(n_cells_);
        parallel_for_each(n_cells_, [&](size_t c) { slots_[c] = {3, int32_t(c)}; });
        if (t->quadratic) d_.warnings.push_back(std::to_string(n_cells_) + " quadratic cells read as their corners");
        return true;
    }

    [[noreturn]] void fail_cells(const char* data_at, size_t token, const std::string& what) {
        if (binary_) fail_at_byte(path_, size_t(data_at - cur_.file_begin) + 4 * token, what);
        fail_at_line(path_, cur_.file_begin, token_position(data_at, cur_.end, token), what);
    }

    void cell_types() {
        const int64_t n = cur_.integer("the number of cell types");
        cur_.next_line();
        if (size_t(n) != n_cells_) cur_.fail("CELL_TYPES lists " + std::to_string(n) + " types for " + std::to_string(n_cells_) + " cells");
        const char* data_at = cur_.p;
        types_ = values("int", size_t(n), "CELL_TYPES").integers;
        types_at_ = data_at;
        have_types_ = true;
    }

    void attribute(const std::string& kw, const char* at) {
        const std::string name = cur_.word();
        size_t comps = kw == "SCALARS" ? 1 : kw == "TENSORS" ? 9 : 3;
        std::string type = "float";
        if (kw == "COLOR_SCALARS") {
            comps = size_t(cur_.integer("the number of color components"));
            type = binary_ ? "unsigned_char" : "float";
        } else if (kw == "TEXTURE_COORDINATES") {
            comps = size_t(cur_.integer("the texture coordinate dimension"));
            type = cur_.word();
        } else {
            type = cur_.word();
        }
        if (kw == "SCALARS") {
            // An optional component count, then LOOKUP_TABLE on the next line.
            const char* save = cur_.p;
            while (cur_.p < cur_.end && (*cur_.p == ' ' || *cur_.p == '\t')) ++cur_.p;
            if (cur_.p < cur_.end && std::isdigit(static_cast<unsigned char>(*cur_.p)))
                comps = size_t(cur_.integer("the number of components"));
            else
                cur_.p = save;
            cur_.next_line();
            const char* look = cur_.p;
            if (upper(cur_.word()) == "LOOKUP_TABLE")
                cur_.next_line();
            else
                cur_.p = look;
        } else {
            cur_.next_line();
        }
        if (comps == 0 || comps > 64) cur_.fail_at(at, kw + " " + name + ": bad component count");
        store(name, values(type, attribute_count_ * comps, (kw + " " + name).c_str()), comps, at);
    }

    void field() {
        cur_.word();  // the field's name
        const int64_t arrays = cur_.integer("the number of field arrays");
        cur_.next_line();
        for (int64_t k = 0; k < arrays; ++k) {
            const char* at = cur_.p;
            const std::string name = cur_.word();
            const int64_t comps = cur_.integer("the array's component count");
            const int64_t tuples = cur_.integer("the array's tuple count");
            const std::string type = cur_.word();
            cur_.next_line();
            if (comps <= 0 || comps > 64 || tuples < 0) cur_.fail_at(at, "FIELD array " + name + ": bad counts");
            Values v = values(type, size_t(comps * tuples), ("FIELD array " + name).c_str());
            if (size_t(tuples) == attribute_count_) store(name, std::move(v), size_t(comps), at);
            else d_.warnings.push_back("skipped the FIELD array '" + name + "' (" + std::to_string(tuples) + " tuples for " +
                                       std::to_string(attribute_count_) + " " + (on_points_ ? "points" : "cells") + ")");
        }
    }

    void metadata() {
        // Up to the next blank line.
        cur_.next_line();
        while (cur_.p < cur_.end) {
            const std::string line = cur_.rest_of_line();
            if (line.empty()) break;
        }
    }

    void store(const std::string& name, Values v, size_t comps, const char* at) {
        if (on_points_ && attribute_count_ != n_points_)
            cur_.fail_at(at, "POINT_DATA " + std::to_string(attribute_count_) + " for " + std::to_string(n_points_) + " points");
        if (!on_points_ && attribute_count_ != n_cells_)
            cur_.fail_at(at, "CELL_DATA " + std::to_string(attribute_count_) + " for " + std::to_string(n_cells_) + " cells");
        pending_.push_back({name, on_points_, comps, std::move(v)});
    }

    void finish() {
        if (!have_points_) fail_file(path_, "no POINTS");
        if (n_cells_ && !have_types_) fail_file(path_, "CELLS without CELL_TYPES");
        size_t quadratic = 0, dropped = 0, n_cells = 0, n_surface = 0;
        const bool fast = uniform_cells();
        if (fast) n_cells = n_cells_;
        if (!fast) slots_.resize(n_cells_);
        for (size_t c = 0; !fast && c < n_cells_; ++c) {
            const int code = int(types_[c]);
            const vtk::VtkCellType* t = vtk::cell_type(code);
            const auto fail_type = [&](const std::string& what) { fail_cell(c, what); };
            if (!t) fail_cell(c, "cell " + std::to_string(c) + " has the cell type " + std::to_string(code) + ", which is not read" +
                              (code == 42 ? " (polyhedron cells need the XML format)" : ""));
            const size_t k = cell_size(c);
            if (t->nodes && k != size_t(t->nodes))
                fail_type("cell " + std::to_string(c) + " is a " + t->name + " with " + std::to_string(k) + " points (needs " +
                          std::to_string(t->nodes) + ")");
            const int64_t* v = cell_points(c);
            for (size_t j = 0; j < k; ++j)
                if (v[j] < 0 || size_t(v[j]) >= n_points_)
                    fail_file(path_, "cell " + std::to_string(c) + " uses point " + std::to_string(v[j]) + ", but there are " +
                                         std::to_string(n_points_) + " points");
            quadratic += t->quadratic;
            if (t->dim == 3) {
                int32_t corners[8];
                for (int j = 0; j < t->corners; ++j)
                    corners[j] = int32_t(v[t->cell == CellType::Wedge ? vtk::kWedgeOrder[j] : j]);
                CellBlock& blk = d_.block(t->cell);
                blk.vertices.insert(blk.vertices.end(), corners, corners + t->corners);
                slots_[c] = {3, int32_t(n_cells++)};
            } else if (t->dim == 2 && t->code != 6) {
                const size_t kept = t->corners ? size_t(t->corners) : k;
                if (kept < 3) fail_type("cell " + std::to_string(c) + " is a polygon with " + std::to_string(kept) + " points");
                for (size_t j = 0; j < kept; ++j) d_.surface.vertices.push_back(int32_t(v[j]));
                d_.surface.offsets.push_back(int32_t(d_.surface.vertices.size()));
                slots_[c] = {2, int32_t(n_surface++)};
            } else {
                ++dropped;
                slots_[c] = {-1, 0};
            }
        }
        if (quadratic) d_.warnings.push_back(std::to_string(quadratic) + " quadratic cells read as their corners");
        if (dropped) d_.warnings.push_back("dropped " + std::to_string(dropped) + " vertex, line and strip cells");
        for (Pending& p : pending_) {
            if (p.points) {
                add_property(Entity::Vertex, p.name, p.values, p.comps, n_points_, [](size_t i) { return int64_t(i); });
                continue;
            }
            for (int kind : {3, 2}) {
                const size_t count = kind == 3 ? n_cells : n_surface;
                if (count == 0) continue;
                std::vector<int64_t> source(count);
                for (size_t c = 0; c < n_cells_; ++c)
                    if (slots_[c].kind == kind) source[size_t(slots_[c].index)] = int64_t(c);
                add_property(kind == 3 ? Entity::Cell : Entity::SurfaceElement, p.name, p.values, p.comps, count,
                             [&](size_t i) { return source[i]; });
            }
        }
    }

    [[noreturn]] void fail_cell(size_t c, const std::string& what) const {
        if (binary_) fail_at_byte(path_, size_t(types_at_ - cur_.file_begin) + 4 * c, what);
        fail_at_line(path_, cur_.file_begin, token_position(types_at_, cur_.end, c), what);
    }

    template <class Source>
    void add_property(Entity e, const std::string& name, const Values& v, size_t comps, size_t n, Source&& source) {
        const DType dt = v.dtype == DType::Bool ? DType::UInt8 : v.dtype;
        Property& p = d_.properties.add(e, name, dt, uint32_t(comps), n);
        for (size_t i = 0; i < n; ++i) {
            const size_t s = size_t(source(i));
            for (size_t k = 0; k < comps; ++k) {
                const size_t j = s * comps + k, o = i * comps + k;
                switch (dt) {
                    case DType::UInt8: p.as<uint8_t>()[o] = uint8_t(v.integer(j)); break;
                    case DType::Int32: p.as<int32_t>()[o] = int32_t(v.integer(j)); break;
                    case DType::UInt32: p.as<uint32_t>()[o] = uint32_t(v.integer(j)); break;
                    case DType::Int64: p.as<int64_t>()[o] = v.integer(j); break;
                    case DType::Float32: p.as<float>()[o] = float(v.real(j)); break;
                    default: p.as<double>()[o] = v.real(j); break;
                }
            }
        }
    }

    const std::string& path_;
    TextCursor cur_;
    VolumeData d_;
    bool binary_ = false, version5_ = false, have_points_ = false, have_types_ = false, on_points_ = true;
    size_t n_points_ = 0, n_cells_ = 0, attribute_count_ = 0;
    std::vector<int64_t> offsets_, connectivity_;
    NumberArray<int64_t> cell_ints_;  // the classic CELLS list, when every cell has uniform_stride_ - 1 points
    size_t uniform_stride_ = 0;
    NumberArray<int64_t> types_;
    const char* types_at_ = nullptr;
    std::vector<CellSlot> slots_;
    std::vector<Pending> pending_;
};

}  // namespace

std::unique_ptr<DataObject> read_vtk(const std::string& path, const FileOptions&) {
    VolumeData d;
    {
        const InputFile file(path);
        d = VtkReader(file, path).read();
    }
    return make_volume_object(std::move(d), path, kPlugin);
}

}  // namespace of::io
