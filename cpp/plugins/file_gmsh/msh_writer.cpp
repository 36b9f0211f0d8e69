#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <span>
#include <tuple>

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/plugins/file_gmsh/msh_elements.h"
#include "openflipper/plugins/file_gmsh/msh_io.h"
#include "openflipper/plugins/file_volume_common/text_rows.h"
#include "openflipper/plugins/file_volume_common/volume_export.h"

namespace of::io {

using namespace volume;

namespace {

// An element of the output, in writing order: surface elements, then cells.
struct Element {
    bool cell;
    size_t index;
};

struct Entity3 {
    int dim, tag, physical;
};

class MshWriter {
public:
    MshWriter(const VolumeMeshObject& vm, const std::string& path, bool binary)
        : vm_(vm), cells_(element_cells(vm, "Gmsh .msh")), path_(path), binary_(binary), out_(path) {}

    void write() {
        plan_entities();
        header();
        physical_names();
        entities();
        nodes();
        elements();
        data();
        out_.close();
        if (split_entities_)
            Logger::instance().warning("file_gmsh", written_path(path_) + ": " + std::to_string(split_entities_) +
                                                        " entities held elements of several physical groups: written as "
                                                        "separate entities with new geometrical tags");
    }

private:
    void put_int(int64_t v) { out_.put_int(v); }
    template <class T>
    void bin(T v) {
        out_.put_binary(v);
    }

    void header() {
        out_.put(binary_ ? "$MeshFormat\n4.1 1 8\n" : "$MeshFormat\n4.1 0 8\n");
        if (binary_) {
            bin(int32_t(1));
            out_.put('\n');
        }
        out_.put("$EndMeshFormat\n");
    }

    void physical_names() {
        const auto& g = vm_.group_names();
        if (g.empty()) return;
        out_.put("$PhysicalNames\n");
        put_int(int64_t(g.size()));
        out_.put('\n');
        for (const auto& n : g) {
            put_int(n.dim), out_.put(' '), put_int(n.id), out_.put(" \""), out_.put(n.name), out_.put("\"\n");
        }
        out_.put("$EndPhysicalNames\n");
    }

    // Entities: one per (dimension, geometrical tag, physical tag) in first-use order.
    void plan_entities() {
        const auto cphys = integer_property(vm_, Entity::Cell, "gmsh:physical");
        const auto cgeom = integer_property(vm_, Entity::Cell, "gmsh:geometrical");
        const auto sphys = integer_property(vm_, Entity::SurfaceElement, "gmsh:physical");
        const auto sgeom = integer_property(vm_, Entity::SurfaceElement, "gmsh:geometrical");
        const SurfaceElements& s = vm_.surface_elements();
        for (size_t e = 0; e < s.size(); ++e) order_.push_back({false, e});
        for (size_t c = 0; c < cells_.n_cells(); ++c) order_.push_back({true, c});
        std::map<std::pair<int, int>, std::set<int>> physicals;  // (dim, geometrical) -> physical tags
        int max_tag = 0;
        const auto tags_of = [&](const Element& el, int& geom, int& phys) {
            const auto& g = el.cell ? cgeom : sgeom;
            const auto& p = el.cell ? cphys : sphys;
            geom = g ? int((*g)[el.index]) : 1;
            phys = p ? int((*p)[el.index]) : 0;
        };
        for (const Element& el : order_) {
            int geom, phys;
            tags_of(el, geom, phys);
            physicals[{el.cell ? 3 : 2, geom}].insert(phys);
            max_tag = std::max(max_tag, geom);
        }
        std::map<std::tuple<int, int, int>, int> entity_of;  // (dim, geom, phys) -> entity tag
        entity_.resize(order_.size());
        for (size_t i = 0; i < order_.size(); ++i) {
            int geom, phys;
            tags_of(order_[i], geom, phys);
            const int dim = order_[i].cell ? 3 : 2;
            auto key = std::make_tuple(dim, geom, phys);
            auto it = entity_of.find(key);
            if (it == entity_of.end()) {
                int tag = geom;
                if (physicals[{dim, geom}].size() > 1 && *physicals[{dim, geom}].begin() != phys) {
                    tag = ++max_tag;
                    ++split_entities_;
                }
                it = entity_of.emplace(key, tag).first;
                entities_.push_back({dim, tag, phys});
            }
            entity_[i] = it->second;
        }
    }

    void entities() {
        size_t count[4] = {0, 0, 0, 0};
        for (const auto& e : entities_) ++count[e.dim];
        const BoundingBox b = vm_.bounding_box();
        out_.put("$Entities\n");
        if (binary_) {
            for (size_t c : count) bin(uint64_t(c));
        } else {
            for (int d = 0; d < 4; ++d) put_int(int64_t(count[d])), out_.put(d < 3 ? ' ' : '\n');
        }
        for (int dim : {2, 3})
            for (const auto& e : entities_) {
                if (e.dim != dim) continue;
                if (binary_) {
                    bin(int32_t(e.tag));
                    for (int a = 0; a < 3; ++a) bin(b.min[size_t(a)]);
                    for (int a = 0; a < 3; ++a) bin(b.max[size_t(a)]);
                    bin(uint64_t(e.physical ? 1 : 0));
                    if (e.physical) bin(int32_t(e.physical));
                    bin(uint64_t(0));
                } else {
                    put_int(e.tag);
                    for (int a = 0; a < 3; ++a) out_.put(' '), out_.put_real(b.min[size_t(a)]);
                    for (int a = 0; a < 3; ++a) out_.put(' '), out_.put_real(b.max[size_t(a)]);
                    out_.put(e.physical ? " 1 " : " 0");
                    if (e.physical) put_int(e.physical);
                    out_.put(" 0\n");
                }
            }
        if (binary_) out_.put('\n');
        out_.put("$EndEntities\n");
    }

    void nodes() {
        const size_t nv = vm_.n_vertices();
        const double* P = vm_.points().data();
        int volume_entity = 1;
        for (const auto& e : entities_)
            if (e.dim == 3) {
                volume_entity = e.tag;
                break;
            }
        out_.put("$Nodes\n");
        if (binary_) {
            bin(uint64_t(1)), bin(uint64_t(nv)), bin(uint64_t(1)), bin(uint64_t(nv));
            bin(int32_t(3)), bin(int32_t(volume_entity)), bin(int32_t(0)), bin(uint64_t(nv));
            for (size_t i = 0; i < nv; ++i) bin(uint64_t(i + 1));
            for (size_t i = 0; i < 3 * nv; ++i) bin(P[i]);
            out_.put('\n');
        } else {
            out_.put("1 "), put_int(int64_t(nv)), out_.put(" 1 "), put_int(int64_t(nv)), out_.put('\n');
            out_.put("3 "), put_int(volume_entity), out_.put(" 0 "), put_int(int64_t(nv)), out_.put('\n');
            write_rows(out_, nv, [&](size_t i, RowText& t) { t.integer(int64_t(i + 1)), t.put('\n'); });
            write_rows(out_, nv, [&](size_t i, RowText& t) {
                t.real(P[3 * i]), t.put(' '), t.real(P[3 * i + 1]), t.put(' '), t.real(P[3 * i + 2]), t.put('\n');
            });
        }
        out_.put("$EndNodes\n");
    }

    std::span<const int32_t> vertices_of(const Element& el) const {
        if (el.cell) return cells_.cell(el.index);
        const SurfaceElements& s = vm_.surface_elements();
        return {s.vertices.data() + s.offsets[el.index], size_t(s.offsets[el.index + 1] - s.offsets[el.index])};
    }
    int code_of(const Element& el) const {
        return el.cell ? msh::cell_code(cells_.type(el.index)) : msh::polygon_code(int(vertices_of(el).size()));
    }

    void elements() {
        // Blocks: runs of elements of one entity and type.
        struct Block {
            size_t first, count;
        };
        std::vector<Block> blocks;
        for (size_t i = 0; i < order_.size(); ++i) {
            if (code_of(order_[i]) == 0)
                throw InvalidInput("Gmsh .msh: surface element " + std::to_string(order_[i].index) + " has " +
                                   std::to_string(vertices_of(order_[i]).size()) + " corners (triangles and quads only)");
            if (blocks.empty() || entity_[i] != entity_[blocks.back().first] ||
                code_of(order_[i]) != code_of(order_[blocks.back().first]) || order_[i].cell != order_[blocks.back().first].cell)
                blocks.push_back({i, 0});
            ++blocks.back().count;
        }
        const size_t n = order_.size();
        out_.put("$Elements\n");
        if (binary_)
            bin(uint64_t(blocks.size())), bin(uint64_t(n)), bin(uint64_t(n ? 1 : 0)), bin(uint64_t(n));
        else
            put_int(int64_t(blocks.size())), out_.put(' '), put_int(int64_t(n)), out_.put(n ? " 1 " : " 0 "), put_int(int64_t(n)),
                out_.put('\n');
        for (const Block& blk : blocks) {
            const Element& first = order_[blk.first];
            const int dim = first.cell ? 3 : 2, code = code_of(first), entity = entity_[blk.first];
            if (binary_) {
                bin(int32_t(dim)), bin(int32_t(entity)), bin(int32_t(code)), bin(uint64_t(blk.count));
                for (size_t i = blk.first; i < blk.first + blk.count; ++i) {
                    bin(uint64_t(i + 1));
                    for (int32_t v : vertices_of(order_[i])) bin(uint64_t(v) + 1);
                }
            } else {
                put_int(dim), out_.put(' '), put_int(entity), out_.put(' '), put_int(code), out_.put(' '),
                    put_int(int64_t(blk.count)), out_.put('\n');
                write_rows(out_, blk.count, [&](size_t r, RowText& t) {
                    const size_t i = blk.first + r;
                    t.integer(int64_t(i + 1));
                    for (int32_t v : vertices_of(order_[i])) t.put(' '), t.integer(int64_t(v) + 1);
                    t.put('\n');
                });
            }
        }
        if (binary_) out_.put('\n');
        out_.put("$EndElements\n");
    }

    void data_header(const char* section, const std::string& name, uint32_t comps, size_t n) {
        out_.put("$"), out_.put(section), out_.put("\n1\n\"");
        out_.put(name);
        out_.put("\"\n1\n0\n3\n0\n");
        put_int(comps), out_.put('\n'), put_int(int64_t(n)), out_.put('\n');
    }
    void data_rows(size_t n, uint32_t comps, const std::function<int64_t(size_t)>& tag,
                   const std::function<double(size_t, size_t)>& value) {
        if (binary_) {
            for (size_t r = 0; r < n; ++r) {
                bin(int32_t(tag(r)));
                for (size_t c = 0; c < comps; ++c) bin(value(r, c));
            }
            out_.put('\n');
            return;
        }
        write_rows(out_, n, [&](size_t r, RowText& t) {
            t.integer(tag(r));
            for (size_t c = 0; c < comps; ++c) t.put(' '), t.real(value(r, c));
            t.put('\n');
        });
    }

    void data() {
        for (const Property& p : vm_.properties().of(Entity::Vertex)) {
            data_header("NodeData", p.name, p.components, vm_.n_vertices());
            data_rows(vm_.n_vertices(), p.components, [](size_t r) { return int64_t(r + 1); },
                      [&](size_t r, size_t c) { return property_value(p, r * p.components + c); });
            out_.put("$EndNodeData\n");
        }
        // Element data: cell and surface properties of one name share a view.
        std::vector<std::string> names;
        for (Entity e : {Entity::SurfaceElement, Entity::Cell})
            for (const Property& p : vm_.properties().of(e))
                if (p.name.rfind("gmsh:", 0) != 0 && std::find(names.begin(), names.end(), p.name) == names.end())
                    names.push_back(p.name);
        for (const std::string& name : names) {
            const Property* sp = vm_.properties().find(Entity::SurfaceElement, name);
            const Property* cp = vm_.properties().find(Entity::Cell, name);
            const Property* either = cp ? cp : sp;  // names come from these properties: one exists
            if (!either) continue;
            const uint32_t comps = either->components;
            if (sp && cp && sp->components != cp->components)
                throw InvalidInput("Gmsh .msh: the cell and surface element properties '" + name + "' differ in components");
            std::vector<size_t> rows;  // indices into order_
            for (size_t i = 0; i < order_.size(); ++i)
                if (order_[i].cell ? cp != nullptr : sp != nullptr) rows.push_back(i);
            data_header("ElementData", name, comps, rows.size());
            data_rows(rows.size(), comps, [&](size_t r) { return int64_t(rows[r] + 1); },
                      [&](size_t r, size_t c) {
                          const Element& el = order_[rows[r]];
                          return property_value(el.cell ? *cp : *sp, el.index * comps + c);
                      });
            out_.put("$EndElementData\n");
        }
    }

    const VolumeMeshObject& vm_;
    const CellVertices& cells_;
    const std::string& path_;
    bool binary_;
    OutputFile out_;
    std::vector<Element> order_;
    std::vector<int> entity_;
    std::vector<Entity3> entities_;
    size_t split_entities_ = 0;
};

}  // namespace

void write_msh(const DataObject& obj, const std::string& path, const FileOptions& opts) {
    MshWriter(volume_to_write(obj, "Gmsh .msh"), path, opts.binary).write();
}

}  // namespace of::io
