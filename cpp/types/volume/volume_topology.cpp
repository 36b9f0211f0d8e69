#include "openflipper/types/volume/volume_topology.h"

#include <tbb/combinable.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <limits>
#include <string>

#include "openflipper/core/errors.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::volume {

using detail::bucket_values;
using detail::exclusive_scan;
using detail::parallel_for_each;

size_t CellVertices::n_cells() const {
    if (!offsets.empty()) return offsets.size() - 1;
    const CellShapeInfo* s = cell_shape(shape);
    return s ? vertices.size() / s->n_vertices : 0;
}

std::span<const int32_t> CellVertices::cell(size_t c) const {
    if (!offsets.empty()) return {vertices.data() + offsets[c], size_t(offsets[c + 1] - offsets[c])};
    const size_t n = cell_shape(shape)->n_vertices;
    return {vertices.data() + c * n, n};
}

namespace {

constexpr int32_t kPad = std::numeric_limits<int32_t>::max();

// A face's vertex set up to orientation: its loop rotated to start at the
// lowest vertex, then read in the direction whose second vertex is lower;
// packed two vertices to a word so keys compare as two integers.
struct FaceKey {
    uint64_t hi = 0, lo = 0;  // (v0, v1), (v2, v3 or kPad)
    bool reversed = false;    // the loop had to be read backwards
    int32_t lowest() const { return int32_t(hi >> 32); }
    size_t size() const { return uint32_t(lo) == uint32_t(kPad) ? 3 : 4; }
    bool same_face(const FaceKey& o) const { return hi == o.hi && lo == o.lo; }
};

FaceKey face_key(const int32_t* loop, size_t n) {
    size_t m = 0;
    for (size_t i = 1; i < n; ++i)
        if (loop[i] < loop[m]) m = i;
    FaceKey k;
    k.reversed = loop[(m + n - 1) % n] < loop[(m + 1) % n];
    uint32_t v[4] = {uint32_t(kPad), uint32_t(kPad), uint32_t(kPad), uint32_t(kPad)};
    for (size_t i = 0; i < n; ++i) v[i] = uint32_t(loop[k.reversed ? (m + n - i) % n : (m + i) % n]);
    k.hi = uint64_t(v[0]) << 32 | v[1];
    k.lo = uint64_t(v[2]) << 32 | v[3];
    return k;
}

// Half-face slot s of the cells: cell slot_cell(s), local face s - cell_offsets[cell].
struct Slots {
    const CellVertices& cells;
    IndexArray cell_offsets;  // C + 1 into the slots
    IndexArray slot_cell;     // mixed meshes only
    int nf = 0;               // faces per cell (uniform meshes)

    int32_t cell_of(size_t s) const { return slot_cell.empty() ? int32_t(s / size_t(nf)) : slot_cell[s]; }
    // The loop of slot s into out; returns its size.
    size_t loop(size_t s, int32_t* out) const {
        const int32_t c = cell_of(s);
        const CellShapeInfo& shape = *cell_shape(cells.type(size_t(c)));
        const size_t k = s - size_t(cell_offsets[size_t(c)]);
        const auto v = cells.cell(size_t(c));
        const size_t n = shape.face_size[k];
        for (size_t i = 0; i < n; ++i) out[i] = v[shape.faces[k][i]];
        return n;
    }
    FaceKey key(size_t s) const {
        int32_t l[4];
        const size_t n = loop(s, l);
        return face_key(l, n);
    }
};

// A cell's directed edges and their reverses, each sorted: equal when
// every edge (a, b) of the cell's faces has a partner (b, a).
void cell_edges(const Faces& f, size_t c, std::vector<std::pair<int32_t, int32_t>>& out,
                std::vector<std::pair<int32_t, int32_t>>& back) {
    out.clear(), back.clear();
    for (int32_t h : f.cell(c)) {
        const size_t n = f.face_size(size_t(h >> 1));
        for (size_t i = 0; i < n; ++i) {
            const int32_t a = f.halfface_vertex(h, i), b = f.halfface_vertex(h, (i + 1) % n);
            out.emplace_back(a, b), back.emplace_back(b, a);
        }
    }
    std::sort(out.begin(), out.end());
    std::sort(back.begin(), back.end());
}

// Every cell's faces must close up: each edge of its faces used by exactly
// two of them (throws InvalidInput naming the first open cell and edge).
// Returns how many cells close only with some face the wrong way round.
size_t check_cells_closed(const Faces& f) {
    const size_t nc = f.n_cells();
    std::atomic<size_t> first_open{nc}, inconsistent{0};
    parallel_for_each(nc, [&](size_t c) {
        std::vector<std::pair<int32_t, int32_t>> out, back;
        cell_edges(f, c, out, back);
        if (out == back) return;
        std::vector<std::pair<int32_t, int32_t>> undirected(out);
        for (auto& e : undirected)
            if (e.first > e.second) std::swap(e.first, e.second);
        std::sort(undirected.begin(), undirected.end());
        bool twice = undirected.size() % 2 == 0;
        for (size_t i = 0; twice && i < undirected.size(); i += 2)
            twice = undirected[i] == undirected[i + 1] && (i + 2 >= undirected.size() || undirected[i + 2] != undirected[i]);
        if (twice) {
            ++inconsistent;
            return;
        }
        size_t cur = first_open.load();
        while (c < cur && !first_open.compare_exchange_weak(cur, c)) {
        }
    });
    const size_t c = first_open.load();
    if (c == nc) return inconsistent.load();
    std::vector<std::pair<int32_t, int32_t>> out, back;
    cell_edges(f, c, out, back);
    std::vector<std::pair<int32_t, int32_t>> undirected(out);
    for (auto& e : undirected)
        if (e.first > e.second) std::swap(e.first, e.second);
    std::sort(undirected.begin(), undirected.end());
    std::pair<int32_t, int32_t> open{-1, -1};
    for (auto e : undirected)
        if (std::count(undirected.begin(), undirected.end(), e) != 2) {
            open = e;
            break;
        }
    throw InvalidInput("cell " + std::to_string(c) + " is not closed: the edge " + std::to_string(open.first) + "-" +
                       std::to_string(open.second) + " belongs to " +
                       std::to_string(std::count(undirected.begin(), undirected.end(), open)) + " of its faces (needs 2)");
}

}  // namespace

Faces faces_from_cells(const CellVertices& cells, size_t n_vertices) {
    const size_t n_cells = cells.n_cells();
    Slots slots{cells, {}, {}, 0};
    if (cells.uniform()) {
        slots.nf = cell_shape(cells.shape)->n_faces;
        slots.cell_offsets.resize(n_cells + 1);
        parallel_for_each(n_cells + 1, [&](size_t c) { slots.cell_offsets[c] = int32_t(c * size_t(slots.nf)); });
    } else {
        exclusive_scan(n_cells, [&](size_t c) { return int64_t(cell_shape(cells.types[c])->n_faces); }, slots.cell_offsets);
        slots.slot_cell.resize(size_t(slots.cell_offsets[n_cells]));
        parallel_for_each(n_cells, [&](size_t c) {
            for (int32_t s = slots.cell_offsets[c]; s < slots.cell_offsets[c + 1]; ++s) slots.slot_cell[size_t(s)] = int32_t(c);
        });
    }
    const size_t n_slots = size_t(slots.cell_offsets[n_cells]);

    // Each slot's face key, once; then slots grouped by their lowest vertex, equal faces side by side.
    std::vector<FaceKey, memory::UninitializedAllocator<FaceKey>> keys(n_slots);
    parallel_for_each(n_slots, [&](size_t s) { keys[s] = slots.key(s); });
    struct Keyed {
        FaceKey key;
        int32_t slot;
    };
    IndexArray start;
    std::vector<Keyed, memory::UninitializedAllocator<Keyed>> bucketed;
    bucket_values(n_slots, n_vertices, [&](size_t s) { return keys[s].lowest(); }, [&](size_t s) { return Keyed{keys[s], int32_t(s)}; },
                  start, bucketed);
    IndexArray owner(n_slots);  // the slot whose face a slot shares, or kNone for the face's first slot
    tbb::combinable<size_t> conflicts, non_manifold;
    parallel_for_each(
        n_vertices,
        [&](size_t b) {
            Keyed* group = bucketed.data() + start[b];
            const size_t n = size_t(start[b + 1] - start[b]);
            if (n == 0) return;
            // Equal faces side by side, each run in slot order.
            std::sort(group, group + n, [](const Keyed& x, const Keyed& y) {
                if (x.key.hi != y.key.hi) return x.key.hi < y.key.hi;
                return x.key.lo != y.key.lo ? x.key.lo < y.key.lo : x.slot < y.slot;
            });
            for (size_t i = 0; i < n;) {
                size_t j = i + 1;
                while (j < n && group[j].key.same_face(group[i].key)) ++j;
                // Slots i, i+2, ... open faces; each next slot is its partner.
                for (size_t k = i; k < j; k += 2) {
                    owner[size_t(group[k].slot)] = kNone;
                    if (k + 1 < j) {
                        owner[size_t(group[k + 1].slot)] = group[k].slot;
                        if (group[k + 1].key.reversed == group[k].key.reversed) ++conflicts.local();
                    }
                }
                if (j - i > 2) ++non_manifold.local();
                i = j;
            }
        },
        256);

    Faces f;
    IndexArray face_of;  // per slot: faces opened before it
    const int64_t n_faces = exclusive_scan(n_slots, [&](size_t s) { return int64_t(owner[s] == kNone); }, face_of);
    // Face sizes in face order: the opening slots' loop sizes.
    IndexArray opener(static_cast<size_t>(n_faces));
    parallel_for_each(n_slots, [&](size_t s) {
        if (owner[s] == kNone) opener[size_t(face_of[s])] = int32_t(s);
    });
    exclusive_scan(size_t(n_faces), [&](size_t fi) { return int64_t(keys[size_t(opener[fi])].size()); }, f.face_offsets);
    f.face_vertices.resize(size_t(f.face_offsets[size_t(n_faces)]));
    f.cell_halffaces.resize(n_slots);
    f.halfface_cell.resize(2 * size_t(n_faces));
    parallel_for_each(size_t(n_faces), [&](size_t fi) { f.halfface_cell[2 * fi + 1] = kNone; });
    parallel_for_each(n_slots, [&](size_t s) {
        const int32_t cell = slots.cell_of(s);
        if (owner[s] == kNone) {
            const int32_t fi = face_of[s];
            slots.loop(s, f.face_vertices.data() + f.face_offsets[size_t(fi)]);
            f.cell_halffaces[s] = 2 * fi;
            f.halfface_cell[2 * size_t(fi)] = cell;
        } else {
            const int32_t fi = face_of[size_t(owner[s])];
            f.cell_halffaces[s] = 2 * fi + 1;
            f.halfface_cell[2 * size_t(fi) + 1] = cell;
        }
    });
    f.cell_offsets = std::move(slots.cell_offsets);
    f.orientation_conflicts = conflicts.combine(std::plus<>());
    f.non_manifold_faces = non_manifold.combine(std::plus<>());
    return f;
}

Faces faces_from_loops(IndexArray face_offsets, IndexArray face_vertices, IndexArray cell_offsets,
                       IndexArray cell_halffaces, size_t n_vertices) {
    Faces f;
    f.face_offsets = std::move(face_offsets);
    f.face_vertices = std::move(face_vertices);
    f.cell_offsets = std::move(cell_offsets);
    f.cell_halffaces = std::move(cell_halffaces);
    if (f.face_offsets.empty()) f.face_offsets.assign(1, 0);
    if (f.cell_offsets.empty()) f.cell_offsets.assign(1, 0);
    const size_t nf = f.n_faces(), nc = f.n_cells();
    for (size_t i = 0; i < nf; ++i) {
        if (f.face_size(i) < 3)
            throw InvalidInput("face " + std::to_string(i) + " has " + std::to_string(f.face_size(i)) +
                               " vertices (a face needs at least 3)");
        for (int32_t v : f.face(i))
            if (v < 0 || size_t(v) >= n_vertices)
                throw InvalidInput("face " + std::to_string(i) + " uses vertex " + std::to_string(v) + ", but there are " +
                                   std::to_string(n_vertices) + " vertices");
    }
    f.halfface_cell.assign(2 * nf, kNone);
    for (size_t c = 0; c < nc; ++c) {
        if (f.cell(c).size() < 4)
            throw InvalidInput("cell " + std::to_string(c) + " has " + std::to_string(f.cell(c).size()) +
                               " faces (a cell needs at least 4)");
        for (int32_t h : f.cell(c)) {
            if (h < 0 || size_t(h) >= 2 * nf)
                throw InvalidInput("cell " + std::to_string(c) + " uses half-face " + std::to_string(h) + ", but there are " +
                                   std::to_string(2 * nf) + " half-faces");
            int32_t& owner = f.halfface_cell[size_t(h)];
            if (owner != kNone)
                throw InvalidInput("half-face " + std::to_string(h) + " belongs to cells " + std::to_string(owner) + " and " +
                                   std::to_string(c));
            owner = int32_t(c);
        }
    }
    f.orientation_conflicts = check_cells_closed(f);
    return f;
}

Faces faces_from_halfedges(const Edges& edges, const IndexArray& face_offsets, IndexArray cell_offsets,
                           IndexArray cell_halffaces, size_t n_vertices) {
    const size_t nf = face_offsets.empty() ? 0 : face_offsets.size() - 1;
    const size_t nh = 2 * edges.n_edges();
    IndexArray vertices(edges.face_halfedges.size());
    const auto from = [&](int32_t h) { return edges.edges[size_t(h ^ (h & 1)) + size_t(h & 1)]; };
    const auto to = [&](int32_t h) { return edges.edges[size_t(h ^ (h & 1)) + size_t(1 - (h & 1))]; };
    for (size_t fi = 0; fi < nf; ++fi) {
        const size_t b = size_t(face_offsets[fi]), e = size_t(face_offsets[fi + 1]);
        if (e - b < 3)
            throw InvalidInput("face " + std::to_string(fi) + " has " + std::to_string(e - b) +
                               " half-edges (a face needs at least 3)");
        for (size_t p = b; p < e; ++p) {
            const int32_t h = edges.face_halfedges[p];
            if (h < 0 || size_t(h) >= nh)
                throw InvalidInput("face " + std::to_string(fi) + " uses half-edge " + std::to_string(h) + ", but there are " +
                                   std::to_string(nh) + " half-edges");
        }
        for (size_t p = b; p < e; ++p) {
            const int32_t h = edges.face_halfedges[p], next = edges.face_halfedges[p + 1 < e ? p + 1 : b];
            if (to(h) != from(next))
                throw InvalidInput("face " + std::to_string(fi) + ": half-edge " + std::to_string(h) + " ends at vertex " +
                                   std::to_string(to(h)) + " but the next, " + std::to_string(next) + ", starts at " +
                                   std::to_string(from(next)) + " (the face's half-edges do not form a loop)");
            vertices[p] = from(h);
        }
    }
    return faces_from_loops(IndexArray(face_offsets), std::move(vertices), std::move(cell_offsets), std::move(cell_halffaces),
                            n_vertices);
}

Edges edges_from_faces(const Faces& faces, size_t n_vertices) {
    const size_t n_corners = faces.face_vertices.size(), nf = faces.n_faces();
    IndexArray next(n_corners);  // the corner after each corner in its face
    parallel_for_each(nf, [&](size_t fi) {
        const int32_t b = faces.face_offsets[fi], e = faces.face_offsets[fi + 1];
        for (int32_t p = b; p < e; ++p) next[size_t(p)] = p + 1 < e ? p + 1 : b;
    });
    const auto from = [&](size_t p) { return faces.face_vertices[p]; };
    const auto to = [&](size_t p) { return faces.face_vertices[size_t(next[p])]; };
    // Corners grouped by their lowest vertex, with the other vertex for the grouping.
    IndexArray start;
    std::vector<std::pair<int32_t, int32_t>, memory::UninitializedAllocator<std::pair<int32_t, int32_t>>> bucketed;  // (other vertex, corner)
    bucket_values(n_corners, n_vertices, [&](size_t p) { return std::min(from(p), to(p)); },
                  [&](size_t p) { return std::pair{std::max(from(p), to(p)), int32_t(p)}; }, start, bucketed);
    IndexArray owner(n_corners);  // the corner that opened a corner's edge, kNone for openers
    parallel_for_each(
        n_vertices,
        [&](size_t b) {
            auto* group = bucketed.data() + start[b];
            const size_t n = size_t(start[b + 1] - start[b]);
            if (n == 0) return;
            std::sort(group, group + n);
            for (size_t i = 0; i < n;) {
                size_t j = i + 1;
                while (j < n && group[j].first == group[i].first) ++j;
                owner[size_t(group[i].second)] = kNone;
                for (size_t k = i + 1; k < j; ++k) owner[size_t(group[k].second)] = group[i].second;
                i = j;
            }
        },
        256);
    IndexArray edge_of;
    const int64_t n_edges = exclusive_scan(n_corners, [&](size_t p) { return int64_t(owner[p] == kNone); }, edge_of);
    Edges out;
    out.edges.resize(2 * size_t(n_edges));
    out.face_halfedges.resize(n_corners);
    parallel_for_each(n_corners, [&](size_t p) {
        if (owner[p] == kNone) {
            const size_t e = size_t(edge_of[p]);
            out.edges[2 * e] = from(p), out.edges[2 * e + 1] = to(p);
            out.face_halfedges[p] = int32_t(2 * e);
        }
    });
    parallel_for_each(n_corners, [&](size_t p) {
        if (owner[p] == kNone) return;
        const int32_t e = edge_of[size_t(owner[p])];
        out.face_halfedges[p] = 2 * e + (out.edges[2 * size_t(e)] == from(p) ? 0 : 1);
    });
    return out;
}

IndexArray cell_tuples_from_faces(const Faces& faces, CellType shape) {
    const bool tet = shape == CellType::Tetrahedron;
    const size_t nv = tet ? 4 : 8, nh = tet ? 4 : 6, fsize = tet ? 3 : 4;
    const size_t nc = faces.n_cells();
    IndexArray tuples(nc * nv);
    std::atomic<size_t> first_bad{nc};
    parallel_for_each(nc, [&](size_t c) {
        const auto hfs = faces.cell(c);
        bool ok = hfs.size() == nh;
        std::array<std::array<int32_t, 4>, 6> loops{};
        for (size_t k = 0; ok && k < nh; ++k) {
            ok = faces.face_size(size_t(hfs[k] >> 1)) == fsize;
            for (size_t i = 0; ok && i < fsize; ++i) loops[k][i] = faces.halfface_vertex(hfs[k], i);
        }
        if (ok && tet) {
            std::array<int32_t, 4> t;
            ok = tet_from_faces(std::span<const std::array<int32_t, 4>, 4>(loops.data(), 4), t);
            if (ok) std::copy(t.begin(), t.end(), tuples.begin() + std::ptrdiff_t(c * nv));
        } else if (ok) {
            std::array<int32_t, 8> h;
            ok = hex_from_faces(std::span<const std::array<int32_t, 4>, 6>(loops.data(), 6), h);
            if (ok) std::copy(h.begin(), h.end(), tuples.begin() + std::ptrdiff_t(c * nv));
        }
        if (!ok) {
            size_t cur = first_bad.load();
            while (c < cur && !first_bad.compare_exchange_weak(cur, c)) {
            }
        }
    });
    if (const size_t c = first_bad.load(); c < nc) {
        std::string faces_text;
        for (int32_t h : faces.cell(c)) {
            faces_text += faces_text.empty() ? "" : ", ";
            faces_text += "(";
            for (size_t i = 0; i < faces.face_size(size_t(h >> 1)); ++i)
                faces_text += (i ? " " : "") + std::to_string(faces.halfface_vertex(h, i));
            faces_text += ")";
        }
        throw InvalidInput("cell " + std::to_string(c) + " is not a closed " + (tet ? "tetrahedron" : "hexahedron") +
                           ": its " + std::to_string(faces.cell(c).size()) + " faces are " + faces_text);
    }
    return tuples;
}

}  // namespace of::volume
