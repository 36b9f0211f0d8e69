// primitives: adds new triangle meshes to the scene: cube, sphere (ico/uv),
// torus, cylinder, cone, plane grid. Interfaces: Algorithm. Batch: yes.
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <vector>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/mesh_object.h"

namespace {

using namespace of;
using P = TriMesh::Point;
constexpr double kPi = std::numbers::pi;

struct Builder {
    std::unique_ptr<TriangleMeshObject> obj = std::make_unique<TriangleMeshObject>();
    std::vector<TriMesh::VertexHandle> v;
    int add(double x, double y, double z) {
        v.push_back(obj->mesh().add_vertex(P(x, y, z)));
        return int(v.size()) - 1;
    }
    void tri(int a, int b, int c) { obj->mesh().add_face(v[size_t(a)], v[size_t(b)], v[size_t(c)]); }
    void quad(int a, int b, int c, int d) { tri(a, b, c), tri(a, c, d); }
    Value finish(FunctionCall& c, const std::string& name) {
        for (auto vh : obj->mesh().vertices()) obj->mesh().property(obj->vertex_source_index(), vh) = 0;
        obj->mesh().update_normals();
        obj->set_name(name);
        return ObjectRef{c.scene.add(std::move(obj))};
    }
};

Value cube(FunctionCall& c) {
    double h = c.get_double("size") / 2;
    Builder b;
    for (int i = 0; i < 8; ++i) b.add(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
    b.quad(0, 2, 3, 1), b.quad(4, 5, 7, 6), b.quad(0, 1, 5, 4), b.quad(2, 6, 7, 3), b.quad(0, 4, 6, 2), b.quad(1, 3, 7, 5);
    return b.finish(c, "cube");
}

Value icosphere(double r, int subdivisions, FunctionCall& c) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    std::vector<std::array<double, 3>> pts = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            pts.push_back({(pts[size_t(a)][0] + pts[size_t(b)][0]) / 2, (pts[size_t(a)][1] + pts[size_t(b)][1]) / 2,
                           (pts[size_t(a)][2] + pts[size_t(b)][2]) / 2});
            return mid[key] = int(pts.size()) - 1;
        };
        std::vector<std::array<int, 3>> next;
        for (auto [a, b2, d] : faces) {
            int ab = midpoint(a, b2), bd = midpoint(b2, d), da = midpoint(d, a);
            next.push_back({a, ab, da}), next.push_back({b2, bd, ab}), next.push_back({d, da, bd}), next.push_back({ab, bd, da});
        }
        faces = std::move(next);
    }
    Builder b;
    for (auto& p : pts) {
        double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        b.add(r * p[0] / n, r * p[1] / n, r * p[2] / n);
    }
    for (auto [a, b2, d] : faces) b.tri(a, b2, d);
    return b.finish(c, "icosphere");
}

// A surface of revolution around z: rings of `seg` vertices at (radius, z), optional pole caps.
Value revolve(FunctionCall& c, const std::string& name, const std::vector<std::pair<double, double>>& rings, int seg,
              bool bottom_pole, double bottom_z, bool top_pole, double top_z) {
    Builder b;
    for (auto [r, z] : rings)
        for (int j = 0; j < seg; ++j) b.add(r * std::cos(2 * kPi * j / seg), r * std::sin(2 * kPi * j / seg), z);
    int nr = int(rings.size());
    for (int i = 0; i + 1 < nr; ++i)
        for (int j = 0; j < seg; ++j) {
            int a = i * seg + j, bb = i * seg + (j + 1) % seg;
            b.quad(a, bb, bb + seg, a + seg);
        }
    if (bottom_pole) {
        int p = b.add(0, 0, bottom_z);
        for (int j = 0; j < seg; ++j) b.tri(p, (j + 1) % seg, j);
    }
    if (top_pole) {
        int p = b.add(0, 0, top_z), o = (nr - 1) * seg;
        for (int j = 0; j < seg; ++j) b.tri(p, o + j, o + (j + 1) % seg);
    }
    return b.finish(c, name);
}

Value sphere(FunctionCall& c) {
    double r = c.get_double("radius");
    if (c.get_string("kind") == "ico") return icosphere(r, int(c.get_int("subdivisions")), c);
    int seg = int(c.get_int("segments")), rings = int(c.get_int("rings"));
    std::vector<std::pair<double, double>> ring;
    for (int i = 1; i < rings; ++i) {
        double th = kPi * i / rings;
        ring.push_back({r * std::sin(th), -r * std::cos(th)});
    }
    return revolve(c, "uv_sphere", ring, seg, true, -r, true, r);
}

Value cylinder(FunctionCall& c) {
    double r = c.get_double("radius"), h = c.get_double("height");
    return revolve(c, "cylinder", {{r, -h / 2}, {r, h / 2}}, int(c.get_int("segments")), c.get_bool("caps"), -h / 2,
                   c.get_bool("caps"), h / 2);
}

Value cone(FunctionCall& c) {
    double r = c.get_double("radius"), h = c.get_double("height");
    return revolve(c, "cone", {{r, 0}}, int(c.get_int("segments")), c.get_bool("caps"), 0, true, h);
}

Value torus(FunctionCall& c) {
    double R = c.get_double("major_radius"), r = c.get_double("minor_radius");
    if (r >= R) throw InvalidInput("primitives.torus: minor_radius must be below major_radius");
    int n = int(c.get_int("segments")), m = int(c.get_int("tube_segments"));
    Builder b;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            double u = 2 * kPi * i / n, w = 2 * kPi * j / m;
            b.add((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w));
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            int a = i * m + j, bb = ((i + 1) % n) * m + j, cc = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
            b.quad(a, bb, cc, d);
        }
    return b.finish(c, "torus");
}

Value plane(FunctionCall& c) {
    double w = c.get_double("width"), h = c.get_double("height");
    int nx = int(c.get_int("x_segments")), ny = int(c.get_int("y_segments"));
    Builder b;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) b.add(w * (double(i) / nx - 0.5), h * (double(j) / ny - 0.5), 0);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            int a = j * (nx + 1) + i;
            b.quad(a, a + 1, a + nx + 2, a + nx + 1);
        }
    return b.finish(c, "plane");
}

FunctionSpec spec(std::string name, std::string doc, std::vector<ParamSpec> params, std::function<Value(FunctionCall&)> fn) {
    FunctionSpec f;
    f.plugin = "primitives";
    f.name = std::move(name);
    f.doc = std::move(doc) + " Adds a new TriangleMesh to the scene and returns it.";
    f.params = std::move(params);
    f.fn = std::move(fn);
    return f;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Primitive meshes: cube, sphere, torus, cylinder, cone, plane";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    auto positive = [](std::string n, std::string doc, double d) {
        return param(std::move(n), ValueType::Double, std::move(doc), d).at_least(1e-12);
    };
    auto count = [](std::string n, std::string doc, int64_t d, double lo) {
        return param(std::move(n), ValueType::Int, std::move(doc), d).range(lo, 100000);
    };
    ctx.add_function(spec("cube", "An axis-aligned cube centred at the origin (12 triangles).",
                          {positive("size", "edge length", 1.0)}, cube));
    ctx.add_function(spec("sphere", "A sphere centred at the origin: an icosphere or a UV sphere with pole vertices.",
                          {positive("radius", "radius", 1.0),
                           param("kind", ValueType::String, "'ico' or 'uv'", std::string("ico")).one_of({"ico", "uv"}),
                           param("subdivisions", ValueType::Int, "ico: 1-to-4 subdivisions of the icosahedron", int64_t(3)).range(0, 8),
                           count("segments", "uv: segments around", 32, 3), count("rings", "uv: rings pole to pole", 16, 2)},
                          sphere));
    ctx.add_function(spec("torus", "A torus around the z axis.",
                          {positive("major_radius", "radius of the centre circle", 1.0),
                           positive("minor_radius", "radius of the tube", 0.25), count("segments", "segments around z", 48, 3),
                           count("tube_segments", "segments around the tube", 24, 3)},
                          torus));
    ctx.add_function(spec("cylinder", "A cylinder along z, centred at the origin.",
                          {positive("radius", "radius", 0.5), positive("height", "height", 1.0),
                           count("segments", "segments around", 32, 3),
                           param("caps", ValueType::Bool, "close the ends (fan to a centre vertex)", true)},
                          cylinder));
    ctx.add_function(spec("cone", "A cone along z, base at z=0 and apex at z=height.",
                          {positive("radius", "base radius", 0.5), positive("height", "height", 1.0),
                           count("segments", "segments around", 32, 3),
                           param("caps", ValueType::Bool, "close the base", true)},
                          cone));
    ctx.add_function(spec("plane", "A grid in the z=0 plane, centred at the origin.",
                          {positive("width", "extent along x", 1.0), positive("height", "extent along y", 1.0),
                           count("x_segments", "cells along x", 10, 1), count("y_segments", "cells along y", 10, 1)},
                          plane));
}

}  // namespace

OF_PLUGIN(init)
