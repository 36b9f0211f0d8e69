#include <algorithm>
#include <functional>
#include <limits>
#include <span>

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_volume_common/text_rows.h"
#include "openflipper/plugins/file_volume_common/volume_export.h"
#include "openflipper/plugins/file_vtk/vtk_io.h"
#include "openflipper/plugins/file_vtk/vtk_types.h"

namespace of::io {

using namespace volume;

namespace {

int vtk_code(CellType t) { return int(t); }  // our cell types are VTK's numbers

std::string legacy_name(const std::string& name, size_t& renamed) {
    std::string out = name;
    for (char& c : out)
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
    if (out.empty()) out = "data";
    renamed += out != name;
    return out;
}

class VtkWriter {
public:
    VtkWriter(const VolumeMeshObject& vm, const std::string& path, bool binary)
        : vm_(vm), cells_(element_cells(vm, "VTK .vtk")), path_(path), binary_(binary), out_(path) {}

    void write() {
        const size_t nv = vm_.n_vertices(), nc = cells_.n_cells(), ns = vm_.surface_elements().size();
        out_.put("# vtk DataFile Version 4.2\n");
        out_.put(vm_.name().empty() ? std::string("openflipper volume mesh") : vm_.name().substr(0, 200));
        out_.put(binary_ ? "\nBINARY\nDATASET UNSTRUCTURED_GRID\n" : "\nASCII\nDATASET UNSTRUCTURED_GRID\n");
        out_.put("POINTS "), out_.put_int(int64_t(nv)), out_.put(" double\n");
        const double* P = vm_.points().data();
        if (binary_) {
            for (size_t i = 0; i < 3 * nv; ++i) out_.put_binary(P[i], true);
            out_.put('\n');
        } else {
            write_rows(out_, nv, [&](size_t i, RowText& t) {
                t.real(P[3 * i]), t.put(' '), t.real(P[3 * i + 1]), t.put(' '), t.real(P[3 * i + 2]), t.put('\n');
            });
        }
        const SurfaceElements& s = vm_.surface_elements();
        const auto points_of = [&](size_t e) -> std::span<const int32_t> {
            if (e < nc) return cells_.cell(e);
            const size_t i = e - nc;
            return {s.vertices.data() + s.offsets[i], size_t(s.offsets[i + 1] - s.offsets[i])};
        };
        const size_t n = nc + ns;
        size_t list = 0;
        for (size_t e = 0; e < n; ++e) list += 1 + points_of(e).size();
        out_.put("CELLS "), out_.put_int(int64_t(n)), out_.put(' '), out_.put_int(int64_t(list)), out_.put('\n');
        const auto point = [&](size_t e, size_t j) {
            const auto v = points_of(e);
            const bool wedge = e < nc && cells_.type(e) == CellType::Wedge;
            return v[wedge ? size_t(vtk::kWedgeOrder[j]) : j];
        };
        if (binary_) {
            for (size_t e = 0; e < n; ++e) {
                const size_t k = points_of(e).size();
                out_.put_binary(int32_t(k), true);
                for (size_t j = 0; j < k; ++j) out_.put_binary(int32_t(point(e, j)), true);
            }
            out_.put('\n');
        } else {
            write_rows(out_, n, [&](size_t e, RowText& t) {
                const size_t k = points_of(e).size();
                t.integer(int64_t(k));
                for (size_t j = 0; j < k; ++j) t.put(' '), t.integer(point(e, j));
                t.put('\n');
            });
        }
        const auto code_of = [&](size_t e) {
            if (e < nc) return vtk_code(cells_.type(e));
            const size_t k = points_of(e).size();
            return k == 3 ? 5 : k == 4 ? 9 : 7;
        };
        out_.put("CELL_TYPES "), out_.put_int(int64_t(n)), out_.put('\n');
        if (binary_) {
            for (size_t e = 0; e < n; ++e) out_.put_binary(int32_t(code_of(e)), true);
            out_.put('\n');
        } else {
            write_rows(out_, n, [&](size_t e, RowText& t) { t.integer(code_of(e)), t.put('\n'); });
        }
        point_data();
        cell_data();
        out_.close();
        if (renamed_)
            Logger::instance().warning("file_vtk", written_path(path_) + ": " + std::to_string(renamed_) +
                                                       " property names had blanks, written with '_' (legacy VTK names are one word)");
    }

private:
    void values(const Property* p, size_t count, size_t comps, const std::function<size_t(size_t)>& index) {
        const DType dt = p ? p->dtype : DType::Float64;
        const auto value = [&](size_t i, size_t k) {
            const size_t src = index(i);
            if (!p || src == size_t(-1)) return dt == DType::Float32 || dt == DType::Float64 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
            return property_value(*p, src * comps + k);
        };
        if (binary_) {
            for (size_t i = 0; i < count; ++i)
                for (size_t k = 0; k < comps; ++k) {
                    const double x = value(i, k);
                    switch (dt) {
                        case DType::Bool:
                        case DType::UInt8: out_.put_binary(uint8_t(x), true); break;
                        case DType::Int32: out_.put_binary(int32_t(x), true); break;
                        case DType::UInt32: out_.put_binary(uint32_t(x), true); break;
                        case DType::Int64: out_.put_binary(int64_t(x), true); break;
                        case DType::Float32: out_.put_binary(float(x), true); break;
                        case DType::Float64: out_.put_binary(x, true); break;
                    }
                }
            out_.put('\n');
            return;
        }
        const bool integral = dt != DType::Float32 && dt != DType::Float64;
        write_rows(out_, count, [&](size_t i, RowText& t) {
            for (size_t k = 0; k < comps; ++k) {
                if (k) t.put(' ');
                if (integral)
                    t.integer(int64_t(value(i, k)));
                else if (dt == DType::Float32)
                    t.real(double(float(value(i, k))));
                else
                    t.real(value(i, k));
            }
            t.put('\n');
        });
    }

    void array(const std::string& name, const Property* p, uint32_t comps, size_t count,
               const std::function<size_t(size_t)>& index) {
        const DType dt = p->dtype;
        out_.put(legacy_name(name, renamed_)), out_.put(' '), out_.put_int(comps), out_.put(' '), out_.put_int(int64_t(count));
        out_.put(' '), out_.put(vtk::data_type_name(dt)), out_.put('\n');
        values(p, count, comps, index);
    }

    void point_data() {
        const auto& props = vm_.properties().of(Entity::Vertex);
        if (props.empty()) return;
        const size_t nv = vm_.n_vertices();
        out_.put("POINT_DATA "), out_.put_int(int64_t(nv)), out_.put("\nFIELD FieldData "), out_.put_int(int64_t(props.size()));
        out_.put('\n');
        for (const Property& p : props) array(p.name, &p, p.components, nv, [](size_t i) { return i; });
    }

    void cell_data() {
        const size_t nc = cells_.n_cells(), ns = vm_.surface_elements().size();
        std::vector<std::string> names;
        for (Entity e : {Entity::Cell, Entity::SurfaceElement})
            for (const Property& p : vm_.properties().of(e))
                if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
        if (names.empty()) return;
        out_.put("CELL_DATA "), out_.put_int(int64_t(nc + ns)), out_.put("\nFIELD FieldData "), out_.put_int(int64_t(names.size()));
        out_.put('\n');
        for (const std::string& name : names) {
            const Property* cp = vm_.properties().find(Entity::Cell, name);
            const Property* sp = vm_.properties().find(Entity::SurfaceElement, name);
            if (cp && sp && (cp->components != sp->components || cp->dtype != sp->dtype))
                throw InvalidInput("VTK .vtk: the cell and surface element properties '" + name + "' differ in type");
            const Property* p = cp ? cp : sp;
            // One array for cells then surface elements; the part a property lacks is NaN or 0.
            struct Proxy {
                const Property* cells;
                size_t nc;
            } proxy{cp, nc};
            out_.put(legacy_name(name, renamed_)), out_.put(' '), out_.put_int(p->components), out_.put(' ');
            out_.put_int(int64_t(nc + ns)), out_.put(' '), out_.put(vtk::data_type_name(p->dtype)), out_.put('\n');
            // Values through whichever property covers the element.
            if (cp && sp) {
                Property joined = *cp;
                joined.bytes = std::make_shared<std::vector<std::byte>>(*cp->bytes);
                joined.bytes->insert(joined.bytes->end(), sp->bytes->begin(), sp->bytes->end());
                values(&joined, nc + ns, p->components, [](size_t i) { return i; });
            } else {
                values(p, nc + ns, p->components, [&](size_t i) -> size_t {
                    if (proxy.cells) return i < proxy.nc ? i : size_t(-1);
                    return i >= proxy.nc ? i - proxy.nc : size_t(-1);
                });
            }
        }
    }

    const VolumeMeshObject& vm_;
    const CellVertices& cells_;
    const std::string& path_;
    bool binary_;
    OutputFile out_;
    size_t renamed_ = 0;
};

}  // namespace

void write_vtk(const DataObject& obj, const std::string& path, const FileOptions& opts) {
    VtkWriter(volume_to_write(obj, "VTK .vtk"), path, opts.binary).write();
}

}  // namespace of::io
