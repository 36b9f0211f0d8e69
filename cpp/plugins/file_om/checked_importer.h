#pragma once
// CheckedImporter: OpenMesh's mesh importer with every handle that
// OpenMesh's OM reader passes checked against the mesh first. That reader
// trusts the file: a damaged index in a connectivity or attribute chunk
// would write outside the mesh's arrays (found by fuzz/fuzz_om). A call with
// an out-of-range handle is skipped and remembered; read_om then rejects
// the file. Handles only stored for later (a face's or a vertex's halfedge,
// a halfedge's face) are checked with the whole mesh after reading.
#include <OpenMesh/Core/IO/importer/ImporterT.hh>

namespace of::io {

template <class Mesh>
class CheckedImporter : public OpenMesh::IO::ImporterT<Mesh> {
    using Base = OpenMesh::IO::ImporterT<Mesh>;
    using VH = OpenMesh::VertexHandle;
    using HH = OpenMesh::HalfedgeHandle;
    using EH = OpenMesh::EdgeHandle;
    using FH = OpenMesh::FaceHandle;
    using Status = OpenMesh::Attributes::StatusInfo;
    using Vec2f = OpenMesh::Vec2f;
    using Vec3f = OpenMesh::Vec3f;
    using Vec3d = OpenMesh::Vec3d;
    using Vec3uc = OpenMesh::Vec3uc;
    using Vec4uc = OpenMesh::Vec4uc;
    using Vec4f = OpenMesh::Vec4f;

public:
    explicit CheckedImporter(Mesh& mesh) : Base(mesh), target_(mesh) {}
    bool bad() const { return bad_; }  // some call had an out-of-range handle

    // new_edge only stores the vertex indices: keep the edge so the file's
    // halfedge numbering stays intact, and reject the file afterwards.
    HH add_edge(VH a, VH b) override {
        ok(a);
        ok(b);
        return Base::add_edge(a, b);
    }
    FH add_face(const typename Base::VHandles& v) override { return Base::add_face(v); }  // checks its own
    FH add_face(HH h) override { return Base::add_face(h); }  // stores h only
    void add_face_texcoords(FH f, VH v, const std::vector<Vec2f>& t) override {
        if (ok(f) && ok(v)) Base::add_face_texcoords(f, v, t);
    }
    void add_face_texcoords(FH f, VH v, const std::vector<Vec3f>& t) override {
        if (ok(f) && ok(v)) Base::add_face_texcoords(f, v, t);
    }
    void set_face_texindex(FH f, int id) override {
        if (ok(f)) Base::set_face_texindex(f, id);
    }

    void set_point(VH v, const Vec3f& p) override {
        if (ok(v)) Base::set_point(v, p);
    }
    void set_halfedge(VH v, HH h) override {
        if (ok(v)) Base::set_halfedge(v, h);
    }
    void set_normal(VH v, const Vec3f& n) override {
        if (ok(v)) Base::set_normal(v, n);
    }
    void set_normal(VH v, const Vec3d& n) override {
        if (ok(v)) Base::set_normal(v, n);
    }
    void set_color(VH v, const Vec3uc& c) override {
        if (ok(v)) Base::set_color(v, c);
    }
    void set_color(VH v, const Vec4uc& c) override {
        if (ok(v)) Base::set_color(v, c);
    }
    void set_color(VH v, const Vec3f& c) override {
        if (ok(v)) Base::set_color(v, c);
    }
    void set_color(VH v, const Vec4f& c) override {
        if (ok(v)) Base::set_color(v, c);
    }
    void set_texcoord(VH v, const Vec2f& t) override {
        if (ok(v)) Base::set_texcoord(v, t);
    }
    void set_texcoord(VH v, const Vec3f& t) override {
        if (ok(v)) Base::set_texcoord(v, t);
    }
    void set_status(VH v, const Status& s) override {
        if (ok(v)) Base::set_status(v, s);
    }

    // set_next also writes the next halfedge's prev: both must exist.
    void set_next(HH h, HH next) override {
        if (ok(h) && ok(next)) Base::set_next(h, next);
    }
    void set_face(HH h, FH f) override {
        if (ok(h)) Base::set_face(h, f);
    }
    void set_texcoord(HH h, const Vec2f& t) override {
        if (ok(h)) Base::set_texcoord(h, t);
    }
    void set_texcoord(HH h, const Vec3f& t) override {
        if (ok(h)) Base::set_texcoord(h, t);
    }
    void set_status(HH h, const Status& s) override {
        if (ok(h)) Base::set_status(h, s);
    }

    void set_color(EH e, const Vec3uc& c) override {
        if (ok(e)) Base::set_color(e, c);
    }
    void set_color(EH e, const Vec4uc& c) override {
        if (ok(e)) Base::set_color(e, c);
    }
    void set_color(EH e, const Vec3f& c) override {
        if (ok(e)) Base::set_color(e, c);
    }
    void set_color(EH e, const Vec4f& c) override {
        if (ok(e)) Base::set_color(e, c);
    }
    void set_status(EH e, const Status& s) override {
        if (ok(e)) Base::set_status(e, s);
    }

    void set_normal(FH f, const Vec3f& n) override {
        if (ok(f)) Base::set_normal(f, n);
    }
    void set_normal(FH f, const Vec3d& n) override {
        if (ok(f)) Base::set_normal(f, n);
    }
    void set_color(FH f, const Vec3uc& c) override {
        if (ok(f)) Base::set_color(f, c);
    }
    void set_color(FH f, const Vec4uc& c) override {
        if (ok(f)) Base::set_color(f, c);
    }
    void set_color(FH f, const Vec3f& c) override {
        if (ok(f)) Base::set_color(f, c);
    }
    void set_color(FH f, const Vec4f& c) override {
        if (ok(f)) Base::set_color(f, c);
    }
    void set_status(FH f, const Status& s) override {
        if (ok(f)) Base::set_status(f, s);
    }

private:
    template <class H>
    bool ok(H h) {
        if (target_.is_valid_handle(h)) return true;
        bad_ = true;
        return false;
    }

    Mesh& target_;
    bool bad_ = false;
};

}  // namespace of::io
