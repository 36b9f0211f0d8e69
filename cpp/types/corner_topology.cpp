#include "openflipper/types/corner_topology.h"

#include <algorithm>
#include <atomic>

#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

using detail::chunk_count;
using detail::parallel_chunks;
constexpr uint32_t kNone = kNoCorner;
constexpr size_t kMinCorners = 1 << 16;  // per chunk: below this, threads cost more than they save
constexpr size_t kMinVertices = 1 << 14;
constexpr uint32_t kAhead = 48;  // corners to prefetch ahead in the stars

void link_polygon_corners(const CleanFaces& c, CornerTopology& t) {
    const size_t nh = c.n_corners();
    t.succ_v.resize(nh);
    t.pred_v.resize(nh);
    t.face_v.resize(nh);
    for (size_t f = 0; f < c.size(); ++f)
        for (uint32_t k = c.offsets[f]; k < c.offsets[f + 1]; ++k) {
            const uint32_t s = k + 1 < c.offsets[f + 1] ? k + 1 : c.offsets[f];
            t.succ_v[k] = s;
            t.pred_v[s] = k;
            t.face_v[k] = uint32_t(f);
        }
}

// The stars: a counting sort of the corners by vertex. Each chunk of
// corners counts and scatters on its own, into slots after the lower
// chunks' corners of the same vertex, so every star stays in corner order.
void build_stars(const CleanFaces& c, size_t nv, CornerTopology& t) {
    const size_t nh = c.n_corners();
    const uint32_t* corner = c.corners;
    const size_t chunks = chunk_count(nh, kMinCorners, 1);
    std::vector<IndexBuffer> pos(chunks);
    parallel_chunks(nh, kMinCorners, 1, [&](size_t ch, size_t b, size_t e) {
        pos[ch].assign(nv, 0);
        uint32_t* cnt = pos[ch].data();
        for (size_t k = b; k < e; ++k) ++cnt[corner[k]];
    });
    t.star_start.resize(nv + 1);
    uint32_t run = 0;
    for (size_t u = 0; u < nv; ++u) {
        t.star_start[u] = run;
        for (auto& p : pos) {
            const uint32_t n = p[u];
            p[u] = run;
            run += n;
        }
    }
    t.star_start[nv] = run;
    t.star.resize(nh);
    parallel_chunks(nh, kMinCorners, 1, [&](size_t ch, size_t b, size_t e) {
        uint32_t* at = pos[ch].data();
        for (size_t k = b; k < e; ++k) {
            t.star[at[corner[k]]++] = uint32_t(k);
        }
    });
}

// Scratch for one star of deg corners, grown as needed.
struct StarScratch {
    std::vector<uint32_t> buf, order;
    uint32_t *to = nullptr, *from = nullptr, *next = nullptr, *n_pred = nullptr, *fan_of = nullptr;
    void fit(uint32_t deg) {
        if (buf.size() < 5 * size_t(deg)) buf.resize(5 * size_t(deg) + 80);
        to = buf.data();
        from = to + deg;
        next = from + deg;
        n_pred = next + deg;
        fan_of = n_pred + deg;
        for (uint32_t i = 0; i < deg; ++i) next[i] = kNone, n_pred[i] = 0;
    }
};

// The rotation around the star st of deg corners: next[i] = the entry j
// with from(j) == to(i) (the corner after i around u), n_pred[j] = how
// many i lead to j. False when an edge has more than two faces or
// inconsistently oriented ones (some i with two candidates, or some j
// reached twice).
bool rotate_star(const uint32_t* st, uint32_t deg, const uint32_t* corner, const CornerTopology& t, StarScratch& s) {
    s.fit(deg);
    for (uint32_t i = 0; i < deg; ++i) {
        s.to[i] = corner[t.succ(st[i])];
        s.from[i] = corner[t.pred(st[i])];
    }
    if (deg <= 16) {  // branch-free: which j matches is unpredictable
        bool unique = true;
        for (uint32_t i = 0; i < deg; ++i) {
            const uint32_t to = s.to[i];
            uint32_t match = kNone, count = 0;
            for (uint32_t j = 0; j < deg; ++j) {
                const bool hit = s.from[j] == to;
                match = hit ? j : match;
                count += hit;
            }
            s.next[i] = match;
            unique &= count <= 1;
        }
        if (!unique) return false;
    } else {  // a high-valence vertex: sort by from instead of comparing all pairs
        s.order.resize(deg);
        for (uint32_t j = 0; j < deg; ++j) s.order[j] = j;
        std::sort(s.order.begin(), s.order.end(), [&](uint32_t a, uint32_t b) { return s.from[a] < s.from[b]; });
        for (uint32_t i = 0; i < deg; ++i) {
            auto lo = std::lower_bound(s.order.begin(), s.order.end(), s.to[i],
                                       [&](uint32_t j, uint32_t v) { return s.from[j] < v; });
            if (lo == s.order.end() || s.from[*lo] != s.to[i]) continue;
            if (lo + 1 != s.order.end() && s.from[lo[1]] == s.to[i]) return false;
            s.next[i] = *lo;
        }
    }
    for (uint32_t i = 0; i < deg; ++i)
        if (s.next[i] != kNone && ++s.n_pred[s.next[i]] > 1) return false;
    return true;
}

// Whether a rotated star is one fan (one path or one cycle through all
// entries); then *start is the path's first entry and *end its last.
bool one_fan(uint32_t deg, const StarScratch& s, uint32_t* start, uint32_t* end) {
    uint32_t paths = 0;
    *start = 0;
    for (uint32_t i = 0; i < deg; ++i)
        if (s.n_pred[i] == 0) ++paths, *start = i;
    if (paths > 1) return false;
    uint32_t seen = 1, j = *start;
    for (; s.next[j] != kNone && s.next[j] != *start; j = s.next[j]) ++seen;
    *end = j;
    return seen == deg;
}

// The fans of a rotated star: fan_of[i]; open fans (paths, which start at
// an entry nothing leads to) are numbered first, in order of their first
// entry, then closed ones (cycles). Returns the number of fans, *open the
// open ones.
uint32_t number_fans(uint32_t deg, StarScratch& s, uint32_t* open) {
    std::fill(s.fan_of, s.fan_of + deg, kNone);
    uint32_t fans = 0;
    for (int pass = 0; pass < 2; ++pass) {
        for (uint32_t i = 0; i < deg; ++i) {
            if (s.fan_of[i] != kNone || (pass == 0 && s.n_pred[i] != 0)) continue;
            for (uint32_t j = i; j != kNone && s.fan_of[j] == kNone; j = s.next[j]) s.fan_of[j] = fans;
            ++fans;
        }
        if (pass == 0) *open = fans;
    }
    return fans;
}

}  // namespace

Linked link_corners(const CleanFaces& c, size_t nv, CornerTopology& t, FanSplits& splits) {
    const size_t nh = c.n_corners();
    t = CornerTopology{};
    if (!c.triangles) link_polygon_corners(c, t);
    build_stars(c, nv, t);

    // Per star: partners (into t.he), the boundary, and which vertices have several fans.
    t.he.assign(nh, kNone);
    std::atomic<bool> conflict{false};
    const size_t chunks = chunk_count(nv, kMinVertices);
    std::vector<std::vector<uint32_t>> several(chunks);
    std::vector<std::vector<CornerTopology::Boundary>> boundary(chunks);
    parallel_chunks(nv, kMinVertices, 4, [&](size_t ch, size_t b, size_t e) {
        StarScratch s;
        for (size_t u = b; u < e && !conflict.load(std::memory_order_relaxed); ++u) {
            const uint32_t* st = t.star.data() + t.star_start[u];
            const uint32_t deg = t.star_start[u + 1] - t.star_start[u];
            if (deg == 0) continue;
            // The corners of a star lie all over the face array: fetch a few stars ahead.
            if (t.star_start[u + 1] + kAhead + deg <= nh)
                for (uint32_t i = 0; i < deg; ++i) __builtin_prefetch(c.corners + st[kAhead + i]);
            if (!rotate_star(st, deg, c.corners, t, s)) {
                conflict = true;
                return;
            }
            for (uint32_t i = 0; i < deg; ++i)
                if (s.next[i] != kNone) t.he[st[i]] = t.pred(st[s.next[i]]);
            uint32_t first = 0, last = 0;
            if (!one_fan(deg, s, &first, &last))
                several[ch].push_back(uint32_t(u));
            else if (s.next[last] == kNone)  // an open fan: u is on the boundary
                boundary[ch].push_back({uint32_t(u), st[last], t.pred(st[first])});
        }
    });
    if (conflict) return Linked::Fallback;

    // Several fans at a vertex: OpenMesh represents several open fans (add_face
    // links them) but not a closed fan beside another, so closed fans beside
    // others get their own vertex, a copy of u; u keeps the open fans (or the first closed one).
    bool several_open = false;
    StarScratch s;
    for (const auto& list : several)
        for (uint32_t u : list) {
            const uint32_t* st = t.star.data() + t.star_start[u];
            const uint32_t deg = t.star_start[u + 1] - t.star_start[u];
            rotate_star(st, deg, c.corners, t, s);
            uint32_t open = 0;
            const uint32_t fans = number_fans(deg, s, &open);
            several_open |= open > 1;
            const uint32_t keep = open > 0 ? open : 1;
            const uint32_t first_new = uint32_t(splits.vertex_of.size());
            for (uint32_t f = keep; f < fans; ++f) splits.vertex_of.push_back(u);
            for (uint32_t i = 0; i < deg; ++i)
                if (s.fan_of[i] >= keep) splits.moves.emplace_back(st[i], first_new + s.fan_of[i] - keep);
        }
    if (!splits.vertex_of.empty()) return Linked::Split;
    if (several_open) return Linked::Fallback;

    // Partners -> halfedges, in place: he[p] already holds p's halfedge when p < k.
    size_t ne = 0;
    for (size_t k = 0; k < nh; ++k) {
        const uint32_t p = t.he[k];
        t.he[k] = (p != kNone && p < k) ? t.he[p] ^ 1u : uint32_t(2 * ne++);
    }
    t.n_edges = ne;
    for (const auto& list : boundary) t.boundary.insert(t.boundary.end(), list.begin(), list.end());
    return Linked::Ok;
}

}  // namespace of
