// The STL corner weld (cpp/plugins/file_stl/stl_weld.cpp) against a
// brute-force reference: a std::map over the coordinates' bit patterns
// (after v + 0, which makes -0 into +0 and leaves NaNs as their bits), the
// points numbered in first-seen order; and its answer to "does a facet use
// a point twice" against a look at the reference's indices.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "openflipper/plugins/file_stl/stl_weld.h"

namespace {

using of::PointBuffer;

template <class T>
uint64_t bits_of(T v) {
    uint64_t u = 0;
    std::memcpy(&u, &v, sizeof(T));
    return u;
}

template <class T>
struct Welded {
    std::vector<double> points;
    of::IndexBuffer indices;
};

// corners: 3 values per corner.
template <class T>
Welded<T> reference(const std::vector<T>& corners) {
    Welded<T> w;
    std::map<std::array<uint64_t, 3>, uint32_t> seen;
    for (size_t i = 0; i < corners.size(); i += 3) {
        T v[3];
        std::array<uint64_t, 3> key;
        for (int k = 0; k < 3; ++k) {
            volatile T zero = T(0);  // a runtime + 0, as a reader does
            v[k] = corners[i + k] + zero;
            key[size_t(k)] = bits_of(v[k]);
        }
        auto [it, fresh] = seen.emplace(key, uint32_t(seen.size()));
        if (fresh)
            for (T c : v) w.points.push_back(double(c));
        w.indices.push_back(it->second);
    }
    return w;
}

// A binary STL's facets (50 bytes each) with these corners and junk normals
// and attributes; corners.size() is a multiple of 9.
std::vector<char> facets_of(const std::vector<float>& corners, std::mt19937_64& rng) {
    const size_t n = corners.size() / 9;
    std::vector<char> f(50 * n);
    for (size_t t = 0; t < n; ++t) {
        for (int b = 0; b < 12; ++b) f[50 * t + size_t(b)] = char(rng());
        std::memcpy(&f[50 * t + 12], &corners[9 * t], 36);
        f[50 * t + 48] = char(rng()), f[50 * t + 49] = char(rng());
    }
    return f;
}

// Whether a facet (indices 3k, 3k + 1, 3k + 2) uses one point twice.
template <class It>
bool repeats(It begin, It end) {
    for (It i = begin; end - i >= 3; i += 3)
        if (i[0] == i[1] || i[1] == i[2] || i[0] == i[2]) return true;
    return false;
}

bool same_bits(const std::vector<double>& a, const PointBuffer& b, size_t from) {
    if (a.size() != b.size() - from) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (bits_of(a[i]) != bits_of(b[from + i])) return false;
    return true;
}

// A soup of n corners drawn from `pool` distinct points (so most repeat),
// with -0 next to +0 and NaNs of several payloads among the coordinates.
template <class T>
std::vector<T> soup(size_t n, size_t pool, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<T> pts(3 * pool);
    const T special[] = {T(0), -T(0), std::numeric_limits<T>::quiet_NaN(), -std::numeric_limits<T>::quiet_NaN(),
                         std::numeric_limits<T>::infinity(), T(1), T(-1)};
    std::uniform_int_distribution<int> small(-3, 3);
    for (T& c : pts) {
        const uint64_t r = rng() % 16;
        if (r < 3) {
            c = special[rng() % std::size(special)];
        } else if (r < 4) {  // a NaN with a random payload
            uint64_t u = bits_of(std::numeric_limits<T>::quiet_NaN()) | (rng() & (sizeof(T) == 4 ? 0x3FFFFF : 0x7FFFFFFFFFFFF));
            std::memcpy(&c, &u, sizeof(T));
        } else if (r < 8) {
            c = T(small(rng));  // few values: points that differ in one coordinate only
        } else {
            c = T(std::ldexp(double(rng() % 1000000), -int(rng() % 20)));
        }
    }
    std::vector<T> out(3 * n);
    for (size_t i = 0; i < n; ++i) std::memcpy(&out[3 * i], &pts[3 * (rng() % pool)], 3 * sizeof(T));
    return out;
}

void expect_binary_matches(const std::vector<float>& corners, uint64_t seed) {
    std::mt19937_64 rng(seed);
    const std::vector<char> f = facets_of(corners, rng);
    const Welded<float> ref = reference(corners);
    PointBuffer pts;
    of::IndexBuffer idx;
    const bool found = of::io::weld_binary_facets(f.data(), corners.size() / 9, pts, idx);
    EXPECT_TRUE(same_bits(ref.points, pts, 0)) << corners.size() / 3 << " corners";
    EXPECT_EQ(ref.indices, idx) << corners.size() / 3 << " corners";
    EXPECT_EQ(found, repeats(ref.indices.begin(), ref.indices.end())) << corners.size() / 3 << " corners";
}

void expect_doubles_match(const std::vector<double>& corners, size_t points_before = 0) {
    const Welded<double> ref = reference(corners);
    PointBuffer pts;
    of::IndexBuffer idx;
    for (size_t i = 0; i < points_before; ++i) {
        pts.insert(pts.end(), {double(i), 0.5, -1.0});
        idx.push_back(uint32_t(7 * i));
    }
    const PointBuffer pts_before = pts;
    const bool found = of::io::weld_corners(corners.data(), corners.size() / 3, pts, idx);
    ASSERT_EQ(idx.size(), points_before + ref.indices.size());
    EXPECT_EQ(found, repeats(ref.indices.begin(), ref.indices.end())) << corners.size() / 3 << " corners";
    for (size_t i = 0; i < 3 * points_before; ++i) EXPECT_EQ(pts[i], pts_before[i]);  // appended, not replaced
    for (size_t i = 0; i < points_before; ++i) EXPECT_EQ(idx[i], 7 * i);
    EXPECT_TRUE(same_bits(ref.points, pts, 3 * points_before)) << corners.size() / 3 << " corners";
    EXPECT_TRUE(std::equal(ref.indices.begin(), ref.indices.end(), idx.begin() + long(points_before)))
        << corners.size() / 3 << " corners";
}

TEST(StlWeld, EmptyInputAppendsNothing) {
    PointBuffer pts{1, 2, 3};
    of::IndexBuffer idx{0};
    EXPECT_FALSE(of::io::weld_binary_facets(nullptr, 0, pts, idx));
    EXPECT_FALSE(of::io::weld_corners(nullptr, 0, pts, idx));
    EXPECT_EQ(pts, (PointBuffer{1, 2, 3}));
    EXPECT_EQ(idx, of::IndexBuffer{0});
}

TEST(StlWeld, SingleTriangle) {
    expect_binary_matches({0, 0, 0, 1, 0, 0, 0, 1, 0}, 1);
    expect_binary_matches({0, 0, 0, -0.f, 0, 0, 0, 0, -0.f}, 2);  // one point: -0 is +0
    PointBuffer pts;
    of::IndexBuffer idx;
    std::mt19937_64 rng(3);
    const std::vector<float> c{0, -0.f, 0, 0, 0, 0, 2, 2, 2};
    of::io::weld_binary_facets(facets_of(c, rng).data(), 1, pts, idx);
    EXPECT_EQ(idx, (of::IndexBuffer{0, 0, 1}));
    ASSERT_EQ(pts.size(), 6u);
    EXPECT_FALSE(std::signbit(pts[1]));  // stored as +0
}

TEST(StlWeld, NanWeldsWithTheSameBitsOnly) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    uint32_t u;
    std::memcpy(&u, &nan, 4);
    u |= 1;
    float other;
    std::memcpy(&other, &u, 4);
    const std::vector<float> c{nan, 0, 0, nan, 0, 0, other, 0, 0, -nan, 0, 0, other, 0, 0, nan, 0, 0};
    expect_binary_matches(c, 4);
    PointBuffer pts;
    of::IndexBuffer idx;
    std::mt19937_64 rng(5);
    of::io::weld_binary_facets(facets_of(c, rng).data(), 2, pts, idx);
    EXPECT_EQ(idx, (of::IndexBuffer{0, 0, 1, 2, 1, 0}));
}

// Soups of binary facets around the weld's chunk size (65536 corners) and
// large enough to run in parallel, few and many distinct points. The chunks
// follow the size and the thread count, so matching the reference at many
// sizes is what says the result does not depend on them.
TEST(StlWeld, BinarySoupsMatchTheReference) {
    uint64_t seed = 10;
    for (size_t facets : {2u, 3u, 100u, 21845u, 21846u, 43690u, 43691u, 65536u, 200001u})
        for (size_t pool : {size_t(1), size_t(7), facets / 2 + 1, 3 * facets})
            expect_binary_matches(soup<float>(3 * facets, pool, seed), seed), ++seed;
}

TEST(StlWeld, DoubleSoupsMatchTheReference) {
    uint64_t seed = 100;
    for (size_t corners : {1u, 2u, 5u, 65535u, 65536u, 65537u, 131073u, 400003u})
        for (size_t pool : {size_t(3), corners / 5 + 1, corners})
            expect_doubles_match(soup<double>(corners, pool, seed++));
    expect_doubles_match(soup<double>(70001, 9000, 7), 4);
}

// One facet that uses a point twice, anywhere among 100001 facets of
// distinct points (4 chunks: 300003 corners cut at multiples of 3, so that
// the facets at corners 150001 and 225002, which a plain cut would split,
// are whole), is found; none, none is.
TEST(StlWeld, AFacetThatUsesAPointTwiceIsFoundAnywhere) {
    constexpr size_t facets = 100001;
    std::vector<float> distinct(9 * facets);
    for (size_t i = 0; i < 3 * facets; ++i)
        distinct[3 * i] = float(i), distinct[3 * i + 1] = 0.5f * float(i % 1024), distinct[3 * i + 2] = -1.0f;
    std::mt19937_64 rng(42);
    auto weld = [&](const std::vector<float>& c) {
        PointBuffer pts;
        of::IndexBuffer idx;
        return of::io::weld_binary_facets(facets_of(c, rng).data(), facets, pts, idx);
    };
    EXPECT_FALSE(weld(distinct));
    for (size_t f : {size_t(0), size_t(24999), size_t(25000), size_t(50000), size_t(75000), facets - 1})
        for (int corner : {1, 2}) {
            std::vector<float> c = distinct;
            std::copy_n(&c[9 * f], 3, &c[9 * f + 3 * size_t(corner)]);  // corner 1 or 2 = corner 0
            EXPECT_TRUE(weld(c)) << "facet " << f << ", corner " << corner;
        }
}

}  // namespace
