#include "openflipper/plugins/smoother/one_ring.h"

#include "openflipper/types/parallel_chunks.h"

#include <algorithm>

namespace of::smooth {

// One walk per vertex (its chain of dependent loads is the costly part):
// each chunk gathers its rings locally, then they are joined in chunk order.
OneRings gather_one_rings(const TriMesh& m, bool with_edges) {
    constexpr size_t kMinItems = 1 << 13;
    const size_t n = m.n_vertices(), chunks = detail::chunk_count(n, kMinItems, 4);
    std::vector<std::vector<int>> local(chunks), local_edge(with_edges ? chunks : 0);
    OneRings r;
    r.begin.assign(n + 1, 0);
    detail::parallel_chunks(n, kMinItems, 4, [&](size_t c, size_t b, size_t e) {
        auto& out = local[c];
        out.reserve(7 * (e - b));
        for (size_t v = b; v < e; ++v) {
            const size_t before = out.size();
            for_each_outgoing(m, TriMesh::VertexHandle(int(v)), [&](TriMesh::HalfedgeHandle h) {
                out.push_back(m.to_vertex_handle(h).idx());
                if (with_edges) local_edge[c].push_back(m.edge_handle(h).idx());
            });
            r.begin[v + 1] = uint32_t(out.size() - before);
        }
    });
    for (size_t v = 0; v < n; ++v) r.begin[v + 1] += r.begin[v];
    r.vertex.resize(r.begin[n]);
    if (with_edges) r.edge.resize(r.begin[n]);
    detail::parallel_chunks(n, kMinItems, 4, [&](size_t c, size_t b, size_t) {
        std::copy(local[c].begin(), local[c].end(), r.vertex.begin() + r.begin[b]);
        if (with_edges) std::copy(local_edge[c].begin(), local_edge[c].end(), r.edge.begin() + r.begin[b]);
    });
    return r;
}

}  // namespace of::smooth
