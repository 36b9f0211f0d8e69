#pragma once
// PointBuffer: vertex positions as flat doubles (x0 y0 z0 x1 ...) for
// readers, writers and numpy, stored as the mesh's own point type so that
// a mesh can adopt the buffer without a copy (see MeshObject's lazy build).
// Sizes count doubles and must be multiples of 3.
#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <cassert>
#include <initializer_list>
#include <vector>

namespace of {

class PointBuffer {
public:
    using Point = OpenMesh::Vec3d;
    static_assert(sizeof(Point) == 3 * sizeof(double), "points are read as flat doubles");

    PointBuffer() = default;
    PointBuffer(std::initializer_list<double> xyz) { assign(xyz.begin(), xyz.end()); }

    size_t size() const { return 3 * p_.size(); }
    bool empty() const { return p_.empty(); }
    // Like OpenMesh's mesh.points()[0].data(): the points' coordinates in a row.
    double* data() { return p_.empty() ? nullptr : p_.front().data(); }
    const double* data() const { return p_.empty() ? nullptr : p_.front().data(); }
    double* begin() { return data(); }
    double* end() { return data() + size(); }
    const double* begin() const { return data(); }
    const double* end() const { return data() + size(); }
    double& operator[](size_t i) { return data()[i]; }
    const double& operator[](size_t i) const { return data()[i]; }

    void resize(size_t n) { assert(n % 3 == 0); p_.resize(n / 3); }
    void reserve(size_t n) { p_.reserve(n / 3); }
    void clear() { p_.clear(); }
    void assign(size_t n, double v) { assert(n % 3 == 0); p_.assign(n / 3, Point(v, v, v)); }
    template <class It>
    void assign(It first, It last) {
        p_.clear();
        insert(end(), first, last);
    }
    // Appends [first, last) (3 values per point); pos must be end().
    template <class It>
    void insert([[maybe_unused]] const double* pos, It first, It last) {
        assert(pos == end());
        for (; first != last; first += 3) p_.emplace_back(double(first[0]), double(first[1]), double(first[2]));
    }
    void insert(const double* pos, std::initializer_list<double> xyz) { insert(pos, xyz.begin(), xyz.end()); }

    // The points as the mesh stores them.
    std::vector<Point>& points() { return p_; }
    const std::vector<Point>& points() const { return p_; }

    friend bool operator==(const PointBuffer& a, const PointBuffer& b) { return a.p_ == b.p_; }

private:
    std::vector<Point> p_;
};

}  // namespace of
