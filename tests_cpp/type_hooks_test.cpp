// The extension points for new types, end to end across the modules: the
// generic ArrayObject (schema, undo-friendly data exchange, encode/decode
// bit for bit), a type written in this test (neither mesh nor point cloud)
// drawn through the mock backend by its own node and GPU builder hooks, an
// ArrayObject type drawn from arrays, and the array selector against brute
// force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "openflipper/core/arrays_part.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/type_registry.h"
#include "openflipper/render/array_gpu.h"
#include "openflipper/render/mock_backend.h"
#include "openflipper/render/renderer.h"
#include "openflipper/scenegraph/geometry_node.h"
#include "openflipper/scenegraph/node_factory.h"
#include "openflipper/selection/array_selector.h"
#include "openflipper/types/array_object.h"

using namespace of;

namespace {

std::vector<ArraySpec> polyline_schema() {
    return {{"points", DType::Float64, {3}, UpdateType::Geometry},
            {"segments", DType::Int32, {2}, UpdateType::Topology},
            {"selection.vertices", DType::Bool, {}, UpdateType::Selection},
            {"selection.segments", DType::Bool, {}, UpdateType::Selection}};
}

std::unique_ptr<ArrayObject> make_polyline(const std::vector<double>& points, const std::vector<int32_t>& segments) {
    auto o = std::make_unique<ArrayObject>("TestPolyline", std::make_shared<const std::vector<ArraySpec>>(polyline_schema()));
    o->set_array("points", NdArray::copy_of(points.data(), {int64_t(points.size() / 3), 3}));
    o->set_array("segments", NdArray::copy_of(segments.data(), {int64_t(segments.size() / 2), 2}));
    return o;
}

// Even-odd point in polygon, written out (the reference for the lasso kernel).
bool in_polygon(const std::vector<double>& xy, double x, double y) {
    bool in = false;
    for (size_t i = 0, j = xy.size() / 2 - 1; i < xy.size() / 2; j = i++) {
        double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
        if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
    }
    return in;
}

class Plain : public Renderer {
public:
    std::string name() const override { return "plain"; }
};

// Keeps the render objects it is asked to draw.
class RecordingBackend : public MockBackend {
public:
    void draw(const RenderObject& ro) override {
        MockBackend::draw(ro);
        drawn.push_back(ro);
    }
    std::vector<RenderObject> drawn;
};

// Renders the scene's graph once with the given modes; returns what was drawn.
std::vector<RenderObject> render_scene(const Scene& scene, RecordingBackend& b, GpuCache& buffers, DrawMode modes) {
    ShaderCache shaders(b);
    auto root = build_scene_graph(scene);
    Camera cam;
    Plain r;
    Frame f{b, shaders, buffers, *root, cam, modes, default_lights(), SortMode::Sorted, {}};
    b.drawn.clear();
    r.render(f);
    return b.drawn;
}

// A type written here the way a third party would: its own data object,
// GPU builder and node, nothing but the hooks connecting them.
class Tetra : public DataObject {
public:
    Tetra() : DataObject("TestTetra") {}
    std::unique_ptr<DataObject> clone() const override { return std::make_unique<Tetra>(); }
    std::array<float, 12> corners{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
};

struct TetraGpu : GpuGeometryBuilder {
    mutable int builds = 0, topology_builds = 0;
    void update(const DataObject& obj, GpuBuild& b) const override {
        ++builds;
        topology_builds += b.topology;
        const auto& t = dynamic_cast<const Tetra&>(obj);
        b.upload(b.geometry.positions, std::vector<float>(t.corners.begin(), t.corners.end()));
        if (b.topology) b.upload(b.geometry.triangles, std::vector<uint32_t>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
        b.geometry.n_vertices = 4;
        b.geometry.n_triangle_indices = 12;
    }
};

class TetraNode final : public ObjectNode {
public:
    using ObjectNode::ObjectNode;

protected:
    void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode) const override {
        GpuGeometry g = sink.geometry(object());
        RenderObject ro = render_object("faces", st);
        ro.attribs = {{0, g.positions, 3, false}};
        ro.index_buffer = g.triangles;
        ro.count = g.n_triangle_indices;
        ro.shader.shading = "flat";
        sink.add(std::move(ro));
    }
};

// Registers a type for one test and removes it after.
struct ScopedType {
    explicit ScopedType(TypeInfo t) : name(t.name) { TypeRegistry::instance().add(std::move(t)); }
    ~ScopedType() { TypeRegistry::instance().remove(name); }
    std::string name;
};

}  // namespace

TEST(ArrayObject, ArraysFollowTheirSchema) {
    auto owned = make_polyline({0, 0, 0, 1, 2, 3, -1, 5, 0.5}, {0, 1, 1, 2});
    ArrayObject& o = *owned;
    EXPECT_EQ(o.rows("points"), 3u);
    EXPECT_EQ(o.shape("segments"), (std::vector<int64_t>{2, 2}));
    EXPECT_EQ(o.values<int32_t>("segments")[3], 2);
    BoundingBox b = o.bounding_box();
    ASSERT_TRUE(b.valid);
    EXPECT_EQ(b.min, (std::array<double, 3>{-1, 0, 0}));
    EXPECT_EQ(b.max, (std::array<double, 3>{1, 5, 3}));
    // Wrong dtype, wrong row shape, unknown name: refused, naming the array, nothing changed.
    const std::vector<float> f(6, 1.0f);
    try {
        o.set_array("points", NdArray::copy_of(f.data(), {2, 3}));
        FAIL();
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("'points' must be float64 (n, 3)"), std::string::npos) << e.what();
    }
    const std::vector<double> d(4, 0.0);
    EXPECT_THROW(o.set_array("points", NdArray::copy_of(d.data(), {2, 2})), InvalidInput);
    try {
        o.values<double>("normals");
        FAIL();
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("has: points, segments, selection.vertices, selection.segments"), std::string::npos);
    }
    EXPECT_EQ(o.rows("points"), 3u);
    o.resize("selection.vertices", 3);
    EXPECT_EQ(o.values<bool>("selection.vertices").size(), 3u);
    EXPECT_FALSE(o.values<bool>("selection.vertices")[2]);
    EXPECT_THROW(ArrayObject("Bad", std::make_shared<const std::vector<ArraySpec>>(std::vector<ArraySpec>{{"a", DType::Bool, {}, UpdateType::Selection}, {"a", DType::Bool, {}, UpdateType::Selection}})),
                 InvalidInput);
}

TEST(ArrayObject, SwapAndAssignKeepStorageWhenShapesMatch) {
    auto pa = make_polyline({0, 0, 0, 1, 0, 0}, {0, 1});
    auto pb = make_polyline({5, 5, 5, 6, 6, 6}, {1, 0});
    ArrayObject& a = *pa;
    ArrayObject& b = *pb;
    const std::byte* storage = a.data("points");
    a.swap_data(b);  // undo and redo: views of a's points stay valid and see the other state
    EXPECT_EQ(a.data("points"), storage);
    EXPECT_EQ(a.values<double>("points")[0], 5.0);
    EXPECT_EQ(b.values<double>("points")[0], 0.0);
    EXPECT_EQ(a.values<int32_t>("segments")[0], 1);
    auto c = a.clone();
    auto longer = make_polyline({0, 0, 0, 1, 0, 0, 2, 0, 0}, {0, 1, 1, 2});
    a.assign_data(*longer);  // a new row count: new storage
    EXPECT_NE(a.data("points"), storage);
    EXPECT_EQ(a.rows("points"), 3u);
    a.assign_data(*c);
    EXPECT_EQ(a.rows("points"), 2u);
    EXPECT_EQ(a.values<double>("points")[3], 6.0);
    ArrayObject other("Other", std::make_shared<const std::vector<ArraySpec>>(polyline_schema()));
    EXPECT_THROW(a.swap_data(other), InvalidInput);
}

// The undo part of a selection change (arrays_part.h): only the selection arrays, restored in place.
TEST(ArraysPart, KeepsOnlyTheArraysOfTheChangeAndSwapsThemBackInPlace) {
    TypeInfo t;
    t.name = "TestSelectionPart";
    t.hooks = array_object_hooks(t.name, polyline_schema());
    ScopedType scoped(t);
    auto make = [&](double x) {
        auto o = t.hooks.create();
        auto& a = dynamic_cast<ArrayObject&>(*o);
        const std::vector<double> p = {x, 0, 0, 1, 0, 0, 2, 0, 0};
        a.set_array("points", NdArray::copy_of(p.data(), {3, 3}));
        a.resize("selection.vertices", 3);
        return o;
    };
    auto obj = make(0.0);
    auto& a = dynamic_cast<ArrayObject&>(*obj);
    auto part = save_arrays_part(a, UpdateType::Selection);
    ASSERT_NE(part, nullptr);
    ASSERT_EQ(part->arrays.size(), 2u);  // selection.vertices and selection.segments, not points or segments
    EXPECT_EQ(part->arrays[0].first, "selection.vertices");
    EXPECT_EQ(part->arrays[1].first, "selection.segments");
    const std::byte* storage = a.data("selection.vertices");
    a.values<bool>("selection.vertices")[1] = true;
    a.values<double>("points")[0] = 9.0;  // not part of the step
    swap_arrays_part(a, *part);           // undo
    EXPECT_EQ(a.data("selection.vertices"), storage);
    EXPECT_FALSE(a.values<bool>("selection.vertices")[1]);
    EXPECT_EQ(a.values<double>("points")[0], 9.0);
    swap_arrays_part(a, *part);           // redo
    EXPECT_TRUE(a.values<bool>("selection.vertices")[1]);

    auto src = make(5.0);
    dynamic_cast<ArrayObject&>(*src).values<bool>("selection.vertices")[2] = true;
    EXPECT_TRUE(assign_arrays(a, *src, UpdateType::Selection));  // the selection only, in place
    EXPECT_EQ(a.data("selection.vertices"), storage);
    EXPECT_TRUE(a.values<bool>("selection.vertices")[2] && !a.values<bool>("selection.vertices")[1]);
    EXPECT_EQ(a.values<double>("points")[0], 9.0);
    auto longer = make(0.0);
    dynamic_cast<ArrayObject&>(*longer).resize("selection.vertices", 4);
    EXPECT_FALSE(assign_arrays(a, *longer, UpdateType::Selection));  // another shape: refused, nothing changed
    EXPECT_TRUE(a.values<bool>("selection.vertices")[2]);
    EXPECT_EQ(save_arrays_part(a, UpdateType::Color), nullptr);  // the type has no color arrays
}

TEST(ArrayObject, EncodeDecodeRoundTripIsBitExact) {
    TypeHooks h = array_object_hooks("TestPolyline", polyline_schema());
    auto obj = h.create();
    auto& o = dynamic_cast<ArrayObject&>(*obj);
    // Bit patterns a text or float round trip would lose: NaN payloads, -0.0, denormals.
    uint64_t nan_bits = 0x7ff8dead'beef0001ull;
    double nan;
    std::memcpy(&nan, &nan_bits, 8);
    const std::vector<double> p = {nan, -0.0, std::numeric_limits<double>::denorm_min(), 1.0 / 3.0, 1e308, -7.25};
    o.set_array("points", NdArray::copy_of(p.data(), {2, 3}));
    const std::vector<int32_t> s = {0, 1};
    o.set_array("segments", NdArray::copy_of(s.data(), {1, 2}));
    o.resize("selection.vertices", 2);
    o.values<bool>("selection.vertices")[1] = true;
    o.attributes["closed"] = false;
    o.attributes["tag"] = std::string("outline");

    EncodedObject e = h.encode(o);
    EXPECT_EQ(e.type, "TestPolyline");
    ASSERT_EQ(e.arrays.size(), 4u);
    auto back = h.decode(e);
    EncodedObject again = h.encode(*back);
    for (auto& [name, a] : e.arrays) {
        ASSERT_TRUE(again.arrays.count(name)) << name;
        EXPECT_TRUE(again.arrays.at(name) == a) << name << ": " << again.arrays.at(name).describe() << " vs " << a.describe();
    }
    EXPECT_EQ(std::memcmp(dynamic_cast<ArrayObject&>(*back).data("points"), p.data(), p.size() * 8), 0);
    EXPECT_EQ(again.attributes, o.attributes);

    // Slots: each array with its storage, shape and update kind.
    auto slots = h.arrays(o);
    ASSERT_EQ(slots.size(), 4u);
    EXPECT_EQ(slots[0].data, o.data("points"));
    EXPECT_EQ(slots[2].update, UpdateType::Selection);
    const std::vector<double> q(6, 2.5);
    h.assign_array(o, "points", NdArray::copy_of(q.data(), {2, 3}));
    EXPECT_EQ(o.values<double>("points")[5], 2.5);
    h.assign_array(o, "points", NdArray::copy_of(q.data(), {1, 3}));  // a new row count: new storage
    EXPECT_EQ(o.rows("points"), 1u);
    EXPECT_THROW(h.assign_array(o, "points", NdArray::copy_of(q.data(), {3, 2})), InvalidInput);  // the row shape stays
    EXPECT_EQ(o.rows("points"), 1u);

    // Data that does not fit the schema is refused, naming the array.
    EncodedObject bad = e;
    bad.arrays["normals"] = e.arrays.at("points");
    EXPECT_THROW(h.decode(bad), InvalidInput);
    bad = e;
    bad.arrays["segments"] = e.arrays.at("points");
    EXPECT_THROW(h.decode(bad), InvalidInput);
    bad = e;
    bad.type = "PointCloud";
    EXPECT_THROW(h.decode(bad), InvalidInput);
}

TEST(TypeHooks, ATypeWrittenHereIsDrawnThroughItsHooks) {
    auto gpu = std::make_shared<TetraGpu>();
    TypeInfo t;
    t.name = "TestTetra";
    t.hooks.create = [] { return std::make_unique<Tetra>(); };
    t.hooks.draw_modes = {"flat", "points"};
    t.hooks.node = node_factory<TetraNode>();
    t.hooks.gpu = gpu;
    ScopedType scoped(std::move(t));

    Scene scene;
    ObjectId id = scene.add(TypeRegistry::instance().get("TestTetra").hooks.create());
    scene.object(id).set_name("tetra");
    RecordingBackend b;
    GpuCache buffers(b);
    auto drawn = render_scene(scene, b, buffers, DrawMode::Flat);
    ASSERT_EQ(drawn.size(), 1u);
    EXPECT_EQ(drawn[0].debug_name, "tetra:faces");
    EXPECT_EQ(drawn[0].object_id, id);
    EXPECT_EQ(drawn[0].count, 12u);
    EXPECT_EQ(buffers.last_upload_bytes(scene.object(id)), 12 * sizeof(float) + 12 * sizeof(uint32_t));
    EXPECT_EQ(gpu->builds, 1);

    render_scene(scene, b, buffers, DrawMode::Flat);  // nothing changed: no rebuild
    EXPECT_EQ(gpu->builds, 1);
    scene.updated(id, UpdateType::Geometry);
    render_scene(scene, b, buffers, DrawMode::Flat);
    EXPECT_EQ(gpu->builds, 2);
    EXPECT_EQ(gpu->topology_builds, 1);  // a geometry update keeps the index buffer
    EXPECT_EQ(buffers.last_upload_bytes(scene.object(id)), 12 * sizeof(float));

    // A mode the type lacks: drawn in the modes it has (the first), one warning for the type and mode.
    size_t warnings = Logger::instance().count(LogLevel::Warning);
    drawn = render_scene(scene, b, buffers, DrawMode::Smooth);
    ASSERT_EQ(drawn.size(), 1u);
    EXPECT_EQ(Logger::instance().count(LogLevel::Warning), warnings + 1);
    render_scene(scene, b, buffers, DrawMode::Smooth);
    EXPECT_EQ(Logger::instance().count(LogLevel::Warning), warnings + 1);
}

TEST(TypeHooks, ObjectsOfTypesWithoutANodeAreLeftOutWithOneWarning) {
    TypeInfo t;
    t.name = "TestInvisible";
    ScopedType scoped(std::move(t));
    struct Invisible : DataObject {
        Invisible() : DataObject("TestInvisible") {}
        std::unique_ptr<DataObject> clone() const override { return std::make_unique<Invisible>(); }
    };
    Scene scene;
    scene.add(std::make_unique<Invisible>());
    scene.add(std::make_unique<Invisible>());
    size_t warnings = Logger::instance().count(LogLevel::Warning);
    auto root = build_scene_graph(scene);
    EXPECT_EQ(Logger::instance().count(LogLevel::Warning), warnings + 1);
    size_t nodes = 0;
    root->traverse(TraversalState{}, [&](const BaseNode&, const TraversalState&) { ++nodes; });
    EXPECT_EQ(nodes, 1u);  // the root alone
}

TEST(TypeHooks, AnArrayTypeIsDrawnFromWhatItsFunctionReturns) {
    TypeInfo t;
    t.name = "TestPolyline";
    t.hooks = array_object_hooks("TestPolyline", polyline_schema());
    t.hooks.draw_modes = {"wireframe", "points"};
    t.hooks.node = node_factory<GeometryNode>();
    int calls = 0;
    t.hooks.gpu = array_gpu([&calls](const DataObject& obj) {
        ++calls;
        const auto& o = dynamic_cast<const ArrayObject&>(obj);
        return DrawArrays{o.array("points"), o.array("segments"), {}, {}, {}};
    });
    ScopedType scoped(std::move(t));

    Scene scene;
    auto obj = make_polyline({0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 1, 1, 2});
    obj->set_name("line");
    ObjectId id = scene.add(std::move(obj));
    RecordingBackend b;
    GpuCache buffers(b);
    auto drawn = render_scene(scene, b, buffers, DrawMode::Wireframe);
    ASSERT_EQ(drawn.size(), 1u);
    EXPECT_EQ(drawn[0].debug_name, "line:edges");
    EXPECT_EQ(drawn[0].primitive, Primitive::Lines);
    EXPECT_EQ(drawn[0].count, 4u);
    drawn = render_scene(scene, b, buffers, DrawMode::Points | DrawMode::Wireframe);
    ASSERT_EQ(drawn.size(), 2u);
    EXPECT_EQ(calls, 1);
    scene.updated(id, UpdateType::Selection);  // what it draws may show the selection
    render_scene(scene, b, buffers, DrawMode::Wireframe);
    EXPECT_EQ(calls, 2);

    // A segment pointing past the points is refused when drawn, naming the type and the array.
    auto& o = dynamic_cast<ArrayObject&>(scene.object(id));
    o.values<int32_t>("segments")[3] = 7;
    scene.updated(id, UpdateType::Topology);
    try {
        render_scene(scene, b, buffers, DrawMode::Wireframe);
        FAIL();
    } catch (const IndexOutOfRange& e) {
        EXPECT_NE(std::string(e.what()).find("TestPolyline geometry: 'lines' refers to point 7 of 3"), std::string::npos) << e.what();
    }
}

TEST(ArraySelector, LassoAndToggleAgainstBruteForce) {
    auto selector = sel::array_selector({{"vertex", "points", "", "selection.vertices"},
                                         {"segment", "points", "segments", "selection.segments"}});
    // A zig-zag of 20 points in the z = 0 plane, seen from +z by an orthographic camera over [-1, 1]^2.
    std::vector<double> p;
    std::vector<int32_t> s;
    for (int i = 0; i < 20; ++i) {
        p.insert(p.end(), {-0.9 + 1.8 * i / 19.0, (i % 2 ? 0.3 : -0.3) + 0.01 * i, 0.0});
        if (i) s.insert(s.end(), {i - 1, i});
    }
    auto owned = make_polyline(p, s);
    ArrayObject& o = *owned;
    sel::ViewParams view;
    view.width = 200, view.height = 100;
    view.projection = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -0.1, 0, 0, 0, -0.9, 1};  // orthographic, z in [-10, 10] -> depth
    view.view = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1};
    auto window = [&](double x, double y) { return std::array<double, 2>{(x + 1) * 0.5 * view.width, (1 - y) * 0.5 * view.height}; };

    const std::vector<double> polygon = {20, 10, 120, 15, 90, 60, 15, 80};
    sel::SelectionRequest r;
    r.metaphor = "volume_lasso";
    r.primitive = "segment";
    r.view = &view;
    r.polygon = polygon;
    auto got = selector->select(o, r);
    std::vector<int64_t> want;
    for (int i = 0; i + 1 < 20; ++i) {
        auto w = window(0.5 * (p[3 * size_t(i)] + p[3 * size_t(i) + 3]), 0.5 * (p[3 * size_t(i) + 1] + p[3 * size_t(i) + 4]));
        if (in_polygon(polygon, w[0], w[1])) want.push_back(i);
    }
    EXPECT_FALSE(want.empty());
    EXPECT_EQ(got, want);

    // Toggle: a click 2 px off the middle of segment 10 picks it; the vertex nearest it is its closer end.
    auto a = window(p[30], p[31]), b = window(p[33], p[34]);
    double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]), dx = b[0] - a[0], dy = b[1] - a[1], l = std::hypot(dx, dy);
    r.metaphor = "toggle";
    r.point = std::array<double, 2>{mx - 2 * dy / l, my + 2 * dx / l};
    EXPECT_EQ(selector->select(o, r), (std::vector<int64_t>{10}));
    r.primitive = "vertex";
    r.point = std::array<double, 2>{a[0] + 1, a[1]};
    EXPECT_EQ(selector->select(o, r), (std::vector<int64_t>{10}));
    r.point = std::array<double, 2>{mx, my + 40};  // far from everything
    EXPECT_TRUE(selector->select(o, r).empty());

    // Masks follow the primitives' counts.
    EXPECT_EQ(selector->mask(o, "segment").size(), 19u);
    EXPECT_EQ(selector->mask(o, "vertex").size(), 20u);
    EXPECT_THROW(sel::array_selector({{"vertex", "points", "", ""}}), InvalidInput);
}
