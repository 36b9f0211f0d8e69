// The command recorder (core): array codec, command JSON, script lines,
// nesting, failed calls, memory bound, replay with mapped ids.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include <nlohmann/json.hpp>

#include "openflipper/core/array_codec.h"
#include "openflipper/core/command.h"
#include "openflipper/core/command_script.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/recorder.h"
#include "openflipper/core/replay.h"
#include "openflipper/core/scene.h"
#include "openflipper/core/text.h"
#include "openflipper/types/mesh_build.h"
#include "openflipper/types/mesh_encoding.h"

using namespace of;
using json = nlohmann::json;

namespace {

NdArray bools(const std::vector<int>& v) {
    std::vector<std::byte> b;
    for (int x : v) b.push_back(std::byte(x));
    return NdArray::from_bytes(DType::Bool, {int64_t(v.size())}, std::move(b));
}

NdArray round_trip(const NdArray& a) { return decode_array_text(encode_array_text(a)); }

std::string encoding_of(const NdArray& a) { return encode_array(a)["encoding"].get<std::string>(); }

// A registry function that adds a Group and names it, calling other recorded calls inside.
void add_group_function() {
    FunctionSpec f;
    f.plugin = "testing_recorder";
    f.name = "make_group";
    f.params = {param("name", ValueType::String, "name", std::string("g"))};
    f.fn = [](FunctionCall& c) -> Value {
        ObjectId id = c.scene.add(std::make_unique<GroupObject>());
        c.scene.set_property(id, "name", c.get_string("name"));
        return ObjectRef{id};
    };
    FunctionRegistry::instance().remove_plugin("testing_recorder");
    FunctionRegistry::instance().add(f);
}

}  // namespace

TEST(ArrayCodec, EveryEncodingRoundTripsBitForBit) {
    std::mt19937_64 rng(7);
    std::vector<double> d(1000);
    for (auto& x : d) x = std::ldexp(double(rng()), -64) * 1e300 - 1e299;
    d[1] = std::numeric_limits<double>::quiet_NaN();
    d[2] = -0.0;
    d[3] = std::numeric_limits<double>::denorm_min();
    NdArray a = NdArray::copy_of(d.data(), {250, 4});
    EXPECT_EQ(encoding_of(a), "zlib+base64");
    NdArray b = round_trip(a);
    ASSERT_EQ(b.shape, a.shape);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.nbytes()), 0);  // NaN and -0.0 included

    std::vector<int64_t> sorted(5000);
    for (size_t i = 0; i < sorted.size(); ++i) sorted[i] = int64_t(3 * i + (i % 7 == 0));
    NdArray s = NdArray::copy_of(sorted.data(), {5000});
    EXPECT_EQ(encoding_of(s), "delta+zlib+base64");
    EXPECT_TRUE(round_trip(s) == s);
    EXPECT_LT(encode_array_text(s).size(), 400u);  // a sorted index list compresses to almost nothing

    NdArray few = bools({0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1});
    EXPECT_EQ(encoding_of(few), "ranges");
    EXPECT_EQ(encode_array(few)["data"], json::parse("[1, 4, 18, 20]"));
    EXPECT_TRUE(round_trip(few) == few);
    std::vector<int> noisy(100000);
    for (auto& x : noisy) x = int(rng() % 3 == 0);
    NdArray mask = bools(noisy);
    EXPECT_EQ(encoding_of(mask), "bits+zlib+base64");
    EXPECT_TRUE(round_trip(mask) == mask);

    const float small[3] = {0.1f, -2.5f, 1e-30f};
    NdArray f = NdArray::copy_of(small, {3});
    EXPECT_EQ(encoding_of(f), "list");
    EXPECT_TRUE(round_trip(f) == f);
    EXPECT_EQ(array_literal(NdArray::copy_of(sorted.data(), {2})), "of.array('int64', (2,), 'list', [1, 3])");
}

TEST(ArrayCodec, ForgedOrCorruptDataIsRefused) {
    EXPECT_THROW(decode_array_text(R"({"dtype": "float64", "shape": [2], "encoding": "list", "data": [1.0]})"), InvalidInput);
    EXPECT_THROW(decode_array_text(R"({"dtype": "int32", "shape": [1], "encoding": "list", "data": [4294967296]})"), InvalidInput);
    EXPECT_THROW(decode_array_text(R"({"dtype": "bool", "shape": [4], "encoding": "ranges", "data": [2, 1]})"), InvalidInput);
    EXPECT_THROW(decode_array_text(R"({"dtype": "bool", "shape": [4], "encoding": "ranges", "data": [0, 9]})"), InvalidInput);
    EXPECT_THROW(decode_array_text(R"({"dtype": "float64", "shape": [1000000000000], "encoding": "zlib+base64", "data": "eJwDAAAAAAE="})"),
                 InvalidInput);  // a claimed size the data cannot hold: refused before allocating
    EXPECT_THROW(decode_array_text(R"({"dtype": "float64", "shape": [1], "encoding": "zlib+base64", "data": "!!!!"})"), InvalidInput);
    EXPECT_THROW(decode_array_text(R"({"dtype": "complex", "shape": [1], "encoding": "list", "data": [1]})"), InvalidInput);
    EXPECT_THROW(decode_array_text(R"({"dtype": "float64", "shape": [1], "encoding": "pickle", "data": ""})"), InvalidInput);
    EXPECT_THROW(decode_array_text("not json"), InvalidInput);
}

TEST(CommandJson, ValuesAndCommandsRoundTripExactly) {
    Command c;
    c.seq = 12;
    c.op = "call";
    c.params = {{"plugin", std::string("p")}, {"function", std::string("f")}};
    const std::vector<double> doubles{0.1, 1.0 / 3.0, std::numeric_limits<double>::infinity(), -1e-310};
    c.args = {{"obj", ObjectRef{3}},
              {"x", 0.30000000000000004},
              {"nan", std::numeric_limits<double>::quiet_NaN()},
              {"n", int64_t(-(int64_t(1) << 62))},
              {"flag", true},
              {"none", std::monostate{}},
              {"text", std::string("caf\xff")},  // not UTF-8: carried as bytes
              {"ints", std::vector<int64_t>{1, 2, 3}},
              {"floats", doubles},
              {"dict", ValueDict{{"a", int64_t(1)}, {"b", std::string("x")}}},
              {"array", NdArray::copy_of(doubles.data(), {2, 2})}};
    c.created = {4, 5};
    std::string text = command_to_json_text(c);
    Command d = command_from_json_text(text);
    EXPECT_EQ(d.seq, 12u);
    EXPECT_EQ(d.created, c.created);
    EXPECT_EQ(command_to_json_text(d), text);
    EXPECT_TRUE(std::isnan(std::get<double>(d.args.at("nan"))));
    EXPECT_EQ(std::get<double>(d.args.at("x")), 0.30000000000000004);
    EXPECT_EQ(std::get<std::string>(d.args.at("text")), "caf\xff");
    EXPECT_EQ(std::get<std::vector<double>>(d.args.at("floats")), doubles);
    EXPECT_TRUE(std::get<NdArray>(d.args.at("array")) == std::get<NdArray>(c.args.at("array")));
    EXPECT_THROW(command_from_json_text(R"({"op": "exec", "params": {}})"), InvalidInput);
    EXPECT_THROW(command_from_json_text(R"({"op": "remove", "params": {"object": {"object": 0}}})"), InvalidInput);
    EXPECT_THROW(command_from_json_text(R"({"op": "clear", "code": "import os"})"), InvalidInput);
}

TEST(ScriptLine, FormsNamesAndCreatedObjects) {
    Command c;
    c.op = "call";
    c.params = {{"plugin", std::string("my-plug in")}, {"function", std::string("f")}};
    c.args = {{"obj", ObjectRef{2}}, {"odd name", int64_t(1)}};
    c.created = {7};
    EXPECT_EQ(script_line(c), "scene.plugins['my-plug in'].f(obj=scene.object(2), **{'odd name': 1})  # creates scene.object(7)");
    Command u;
    u.op = "update";
    u.params = {{"object", ObjectRef{1}}, {"what", int64_t(uint32_t(UpdateType::Geometry | UpdateType::Selection))}};
    EXPECT_EQ(script_line(u), "scene.object(1).update(of.Update.GEOMETRY | of.Update.SELECTION)");
    Command l;
    l.op = "load";
    l.params = {{"path", std::string("/d/caf\xff.off")}, {"force_triangles", false}, {"as_type", std::string()}};
    EXPECT_EQ(script_line(l), "scene.load('/d/caf\\udcff.off')");  // a surrogate escape, as os.fsdecode gives it
    EXPECT_FALSE(is_python_identifier("class"));
    EXPECT_FALSE(is_python_identifier("my-plug"));
    EXPECT_TRUE(is_python_identifier("selection"));
}

TEST(Recorder, NestedCallsRecordOnlyTheOuterCommandWithWhatItCreated) {
    add_group_function();
    Scene s;
    std::vector<uint64_t> events;
    s.events().subscribe<CommandRecorded>([&](const CommandRecorded& e) { events.push_back(e.command->seq); });
    ObjectId outer = s.add(std::make_unique<GroupObject>());
    FunctionRegistry::instance().call(s, "testing_recorder", "make_group", {}, {{"name", std::string("inner")}});
    auto cs = s.recorder().commands();
    ASSERT_EQ(cs.size(), 2u);
    EXPECT_EQ(cs[0]->op, "add");
    EXPECT_EQ(cs[1]->op, "call");
    EXPECT_EQ(cs[1]->created, std::vector<ObjectId>{outer + 1});
    EXPECT_EQ(events, (std::vector<uint64_t>{1, 2}));
    FunctionRegistry::instance().remove_plugin("testing_recorder");
}

TEST(Recorder, FailedCallsChangeAndRecordNothing) {
    Scene s;
    ObjectId g = s.add(std::make_unique<GroupObject>());
    ObjectId child = s.add(std::make_unique<GroupObject>(), g);
    const size_t n = s.recorder().size();
    auto plain = std::make_unique<GroupObject>();
    EXPECT_THROW(s.add(std::move(plain), 99), InvalidInput);  // no such parent: no ghost
    EXPECT_THROW(s.set_parent(g, child), InvalidInput);         // a cycle
    EXPECT_THROW(s.set_property(g, "name", std::string("bad\xff")), InvalidInput);
    EXPECT_THROW(s.set_property(g, "visible", int64_t(1)), InvalidInput);
    EXPECT_THROW(s.set_property(g, "no_such", true), InvalidInput);
    EXPECT_THROW(s.undo(g), InvalidInput);
    EXPECT_EQ(s.recorder().size(), n);
    EXPECT_EQ(s.ids(), (std::vector<ObjectId>{g, child}));
    EXPECT_EQ(s.add(std::make_unique<GroupObject>()), child + 1);  // ids did not shift
}

TEST(Recorder, MemoryIsBoundedBySpillingToAFileThatIsReadBack) {
    std::string spill;
    {
        Scene s;
        s.recorder().set_memory_limit(64 << 10);
        ObjectId g = s.add(std::make_unique<GroupObject>());
        for (int i = 0; i < 200; ++i) s.set_property(g, "name", std::string(2000, char('a' + i % 26)));
        EXPECT_LE(s.recorder().memory(), size_t(64) << 10);
        EXPECT_GT(s.recorder().spilled(), 0u);
        spill = s.recorder().spill_path();
        EXPECT_TRUE(std::filesystem::exists(spill));
        auto cs = s.recorder().commands();
        ASSERT_EQ(cs.size(), 201u);
        for (size_t i = 0; i < cs.size(); ++i) EXPECT_EQ(cs[i]->seq, i + 1);
        EXPECT_EQ(std::get<std::string>(cs[150]->params.at("value")), std::string(2000, char('a' + 149 % 26)));
        s.recorder().clear();
        EXPECT_EQ(s.recorder().size(), 0u);
        s.set_property(g, "name", std::string("after clear"));
        EXPECT_EQ(s.recorder().commands().front()->seq, 202u);  // numbers go on
    }
    EXPECT_FALSE(std::filesystem::exists(spill));  // removed with the scene
}

TEST(Replayer, MapsTheLogsObjectsAndNeverTouchesOthers) {
    Scene a;
    ObjectId g = a.add(std::make_unique<GroupObject>());
    ObjectId h = a.add(std::make_unique<GroupObject>());
    a.set_property(g, "name", std::string("parts"));
    a.set_parent(h, g);
    a.set_property(h, "visible", false);
    a.remove(g);

    Scene b;
    ObjectId mine = b.add(std::make_unique<GroupObject>());
    b.set_property(mine, "name", std::string("mine"));
    Replayer r(b);
    for (auto& c : a.recorder().commands()) r.run(command_from_json_text(command_to_json_text(*c)));  // through JSON
    EXPECT_EQ(r.map(g), mine + 1);
    EXPECT_EQ(r.map(h), mine + 2);
    EXPECT_EQ(b.ids(), std::vector<ObjectId>{mine});  // the replayed group went, with its child; "mine" stayed
    EXPECT_EQ(b.object(mine).name(), "mine");
    Command rename;
    rename.op = "set";
    rename.params = {{"object", ObjectRef{mine}}, {"property", std::string("name")}, {"value", std::string("taken over")}};
    Replayer fresh(b);
    EXPECT_THROW(fresh.run(rename), InvalidInput);  // a log naming an object it did not create: refused
    rename.params["object"] = ObjectRef{77};
    EXPECT_THROW(r.run(rename), InvalidInput);
    EXPECT_EQ(b.object(mine).name(), "mine");
}

TEST(Text, Utf8IsCheckedAndRepaired) {
    EXPECT_TRUE(is_utf8("W\xc3\xbcrfel"));
    EXPECT_FALSE(is_utf8("caf\xff"));
    EXPECT_FALSE(is_utf8("\xed\xa0\x80"));  // a surrogate
    EXPECT_EQ(to_utf8("caf\xff"), "caf\xef\xbf\xbd");
    EXPECT_EQ(python_str_literal("it's\n\xff"), "'it\\'s\\n\\udcff'");
}

TEST(MeshEncoding, EncodeDecodeIsExactAndAssignChecksShapes) {
    MeshArrays a;
    a.points = PointBuffer{0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.3, 0.3, 1.0 / 7.0};
    a.face_offsets.assign({0, 3, 6, 9, 12});
    a.face_indices.assign({0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
    auto m = build_triangle_mesh(a);
    m->halfedge_selection_data()[3] = 1;
    m->face_selection_data()[2] = 1;
    m->mesh().request_vertex_colors();
    m->mesh().set_color(OpenMesh::VertexHandle(1), {0.25f, 0.5f, 0.75f, 1.0f});
    m->mesh().set_normal(OpenMesh::VertexHandle(0), {0, 0, 1});  // not what the points give: kept as it is
    TypeHooks hooks;
    set_mesh_recording_hooks<TriangleMeshObject>(hooks);
    EncodedObject e = hooks.encode(*m);
    EXPECT_FALSE(e.arrays.count("selection.vertices"));  // all zero: not carried
    // Through JSON, as a log carries it.
    for (auto& [name, arr] : e.arrays) arr = decode_array_text(encode_array_text(arr));
    auto back = hooks.decode(e);
    EncodedObject again = hooks.encode(*back);
    ASSERT_EQ(again.arrays.size(), e.arrays.size());
    for (auto& [name, arr] : e.arrays) EXPECT_TRUE(again.arrays.at(name) == arr) << name;
    auto* t = as_triangle_mesh(back.get());
    EXPECT_EQ(t->mesh().normal(OpenMesh::VertexHandle(0)), OpenMesh::Vec3d(0, 0, 1));
    EXPECT_EQ(t->halfedge_selection_data()[3], 1);
    const double wrong[6] = {};
    EXPECT_THROW(hooks.assign_array(*back, "points", NdArray::copy_of(wrong, {2, 3})), InvalidInput);
    EXPECT_THROW(hooks.assign_array(*back, "no_such", NdArray::copy_of(wrong, {2, 3})), InvalidInput);
    e.arrays["face_indices"] = NdArray::copy_of(std::vector<int32_t>{0, 2, 9, 0, 1, 3, 0, 3, 2, 1, 2, 3}.data(), {12});
    EXPECT_THROW(hooks.decode(e), InvalidInput);  // an index beyond the points: refused
}
