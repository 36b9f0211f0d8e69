#pragma once
// collapse_halfedge: OpenMesh's PolyConnectivity::collapse (collapse_edge,
// then collapse_loop on each side that became a 2-gon) written with the
// mesh's inline low-level setters: the same handles change, in the same
// order, and the same elements are marked deleted, so garbage collection
// gives the same mesh (tests_cpp/decimater_test.cpp compares the two
// halfedge for halfedge). Why a copy: see collapse_legality.h (Debian's
// libOpenMeshCore runs collapse() with assertions on;
// bench/decimater_inlined_bench.cpp times both).
#include <OpenMesh/Core/Mesh/Handles.hh>

namespace of::decimation {

namespace detail {

// PolyConnectivity::adjust_outgoing_halfedge: the first boundary halfedge
// met clockwise from v's current one becomes v's outgoing halfedge.
template <class Mesh>
void adjust_outgoing(Mesh& m, typename Mesh::VertexHandle v) {
    const auto start = m.halfedge_handle(v);
    if (!start.is_valid()) return;
    auto h = start;
    do {
        if (!m.face_handle(h).is_valid()) {
            m.set_halfedge_handle(v, h);
            return;
        }
        h = m.next_halfedge_handle(m.opposite_halfedge_handle(h));
    } while (h != start);
}

// PolyConnectivity::collapse_loop: removes the 2-gon h0, h1 (next of h0),
// merging h0's edge into h1's.
template <class Mesh>
void collapse_loop(Mesh& m, typename Mesh::HalfedgeHandle h0) {
    const auto h1 = m.next_halfedge_handle(h0);
    const auto o0 = m.opposite_halfedge_handle(h0), o1 = m.opposite_halfedge_handle(h1);
    const auto v0 = m.to_vertex_handle(h0), v1 = m.to_vertex_handle(h1);
    const auto fh = m.face_handle(h0), fo = m.face_handle(o0);
    m.set_next_halfedge_handle(h1, m.next_halfedge_handle(o0));
    m.set_next_halfedge_handle(m.prev_halfedge_handle(o0), h1);
    m.set_face_handle(h1, fo);
    m.set_halfedge_handle(v0, h1);
    adjust_outgoing(m, v0);
    m.set_halfedge_handle(v1, o1);
    adjust_outgoing(m, v1);
    if (fo.is_valid() && m.halfedge_handle(fo) == o0) m.set_halfedge_handle(fo, h1);
    if (fh.is_valid()) {
        m.set_halfedge_handle(fh, typename Mesh::HalfedgeHandle());
        m.status(fh).set_deleted(true);
    }
    m.status(m.edge_handle(h0)).set_deleted(true);
    if (m.has_halfedge_status()) {
        m.status(h0).set_deleted(true);
        m.status(o0).set_deleted(true);
    }
}

// PolyConnectivity::collapse_edge: moves the from-vertex of h onto its
// to-vertex and deletes the from-vertex and h's edge.
template <class Mesh>
void collapse_edge(Mesh& m, typename Mesh::HalfedgeHandle h) {
    const auto hn = m.next_halfedge_handle(h), hp = m.prev_halfedge_handle(h);
    const auto o = m.opposite_halfedge_handle(h);
    const auto on = m.next_halfedge_handle(o), op = m.prev_halfedge_handle(o);
    const auto fh = m.face_handle(h), fo = m.face_handle(o);
    const auto vh = m.to_vertex_handle(h), vo = m.to_vertex_handle(o);
    // Incoming halfedges of vo (the loop changes no next/opposite link).
    if (const auto start = m.halfedge_handle(vo); start.is_valid()) {
        auto out = start;
        do {
            const auto in = m.opposite_halfedge_handle(out);
            m.set_vertex_handle(in, vh);
            out = m.next_halfedge_handle(in);
        } while (out != start);
    }
    m.set_next_halfedge_handle(hp, hn);
    m.set_next_halfedge_handle(op, on);
    if (fh.is_valid()) m.set_halfedge_handle(fh, hn);
    if (fo.is_valid()) m.set_halfedge_handle(fo, on);
    if (m.halfedge_handle(vh) == o) m.set_halfedge_handle(vh, hn);
    adjust_outgoing(m, vh);
    m.set_isolated(vo);
    m.status(m.edge_handle(h)).set_deleted(true);
    m.status(vo).set_deleted(true);
    if (m.has_halfedge_status()) {
        m.status(h).set_deleted(true);
        m.status(o).set_deleted(true);
    }
}

}  // namespace detail

// mesh.collapse(h) for a triangle mesh: h's from-vertex goes into its
// to-vertex. Preconditions as OpenMesh's (is_collapse_ok).
template <class Mesh>
void collapse_halfedge(Mesh& m, typename Mesh::HalfedgeHandle h0) {
    const auto h1 = m.next_halfedge_handle(h0);
    const auto o1 = m.next_halfedge_handle(m.opposite_halfedge_handle(h0));
    detail::collapse_edge(m, h0);
    if (m.next_halfedge_handle(m.next_halfedge_handle(h1)) == h1) detail::collapse_loop(m, m.next_halfedge_handle(h1));
    if (m.next_halfedge_handle(m.next_halfedge_handle(o1)) == o1) detail::collapse_loop(m, o1);
}

// The collapse a decimation engine makes: this copy, or OpenMesh's own
// (for bench/decimater_inlined_bench.cpp, which times the engine with each).
struct InlinedCollapse {
    template <class Mesh>
    void operator()(Mesh& m, typename Mesh::HalfedgeHandle h) const { collapse_halfedge(m, h); }
};
struct OpenMeshCollapse {
    template <class Mesh>
    void operator()(Mesh& m, typename Mesh::HalfedgeHandle h) const { m.collapse(h); }
};

}  // namespace of::decimation
