// Core: scene, updates, event bus, logger, function registry, script log, plug-in manager, printable text.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "openflipper/core/atomic_write.h"
#include "openflipper/core/command_script.h"
#include "openflipper/core/concurrent_change_error.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/event_bus.h"
#include "openflipper/core/file_system_error.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/input_device.h"
#include "openflipper/core/input_event.h"
#include "openflipper/core/logger.h"
#include "openflipper/core/plugin_interfaces.h"
#include "openflipper/core/plugin_manager.h"
#include "openflipper/core/text.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/mesh_build.h"

using namespace of;

TEST(Scene, IdsAreSequentialPerScene) {
    Scene a, b;
    EXPECT_EQ(a.add(std::make_unique<GroupObject>()), 1);
    EXPECT_EQ(a.add(std::make_unique<GroupObject>()), 2);
    EXPECT_EQ(b.add(std::make_unique<GroupObject>()), 1);
    EXPECT_EQ(a.ids().size(), 2u);
    EXPECT_EQ(b.ids().size(), 1u);
}

TEST(Scene, RemovedObjectsRaiseAndSharedHandlesSurvive) {
    Scene s;
    ObjectId id = s.add(std::make_unique<GroupObject>());
    auto keep = s.shared(id);
    s.remove(id);
    EXPECT_TRUE(keep->deleted());
    EXPECT_THROW(s.object(id), ObjectDeletedError);
    EXPECT_THROW(s.object(99), InvalidInput);
    EXPECT_THROW(s.remove(id), ObjectDeletedError);
}

TEST(Scene, RemovingAGroupRemovesItsChildren) {
    Scene s;
    ObjectId g = s.add(std::make_unique<GroupObject>());
    ObjectId c = s.add(std::make_unique<GroupObject>(), g);
    ObjectId other = s.add(std::make_unique<GroupObject>());
    EXPECT_EQ(s.children(g), std::vector<ObjectId>{c});
    EXPECT_THROW(s.set_parent(g, c), InvalidInput);  // cycle
    s.remove(g);
    EXPECT_FALSE(s.contains(c));
    EXPECT_TRUE(s.contains(other));
}

TEST(Scene, UpdatedBumpsVersionsAndNotifies) {
    Scene s;
    ObjectId id = s.add(std::make_unique<GroupObject>());
    std::vector<std::pair<ObjectId, UpdateType>> seen;
    s.events().subscribe<ObjectUpdated>([&](const ObjectUpdated& e) { seen.push_back({e.id, e.type}); });
    auto& obj = s.object(id);
    uint64_t geo = obj.version(UpdateType::Geometry), sel = obj.version(UpdateType::Selection);
    s.updated(id, UpdateType::Selection);
    EXPECT_EQ(obj.version(UpdateType::Geometry), geo);
    EXPECT_GT(obj.version(UpdateType::Selection), sel);
    s.updated(id, UpdateType::Topology);
    EXPECT_GT(obj.version(UpdateType::Geometry), geo);  // topology implies geometry
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen[0].second, UpdateType::Selection);
    EXPECT_EQ(update_type_names(UpdateType::Geometry | UpdateType::Selection), "GEOMETRY|SELECTION");
}

TEST(EventBus, QueuedEventsArriveInOrderFromManyThreads) {
    EventBus bus;
    std::vector<int> got;
    bus.subscribe<JobProgressEvent>([&](const JobProgressEvent& e) { got.push_back(e.job_id); });
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&bus, t] {
            for (int i = 0; i < 250; ++i) bus.post(JobProgressEvent{t * 1000 + i, 0.0, ""});
        });
    for (auto& th : threads) th.join();
    EXPECT_TRUE(got.empty());  // nothing before draining
    EXPECT_EQ(bus.pending(), 1000u);
    EXPECT_EQ(bus.process_events(), 1000u);
    ASSERT_EQ(got.size(), 1000u);
    // Per thread, order is preserved.
    for (int t = 0; t < 4; ++t) {
        int last = -1;
        for (int id : got)
            if (id / 1000 == t) {
                EXPECT_GT(id, last);
                last = id;
            }
    }
}

TEST(EventBus, FailingHandlerDoesNotStopOthersAndUnsubscribeWorks) {
    EventBus bus;
    int calls = 0;
    bus.subscribe<ObjectAdded>([](const ObjectAdded&) { throw std::runtime_error("boom"); });
    auto id = bus.subscribe<ObjectAdded>([&](const ObjectAdded&) { ++calls; });
    bus.publish(ObjectAdded{1});
    EXPECT_EQ(calls, 1);
    bus.unsubscribe(id);
    bus.publish(ObjectAdded{2});
    EXPECT_EQ(calls, 1);
}

TEST(Logger, SinksReceiveRecordsAtOrAboveLevel) {
    std::vector<LogRecord> got;
    int sink = log().add_sink([&](const LogRecord& r) { got.push_back(r); });
    log().set_level(LogLevel::Info);
    log().debug("t", "hidden");
    log().warning("t", "shown");
    log().remove_sink(sink);
    log().warning("t", "after removal");
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].message, "shown");
    EXPECT_EQ(got[0].level, LogLevel::Warning);
}

static FunctionSpec scale_spec() {
    FunctionSpec f;
    f.plugin = "testing_core";
    f.name = "scale";
    f.doc = "multiplies";
    f.params = {required_param("x", ValueType::Double, "value"),
                param("factor", ValueType::Double, "factor", 2.0).range(0, 10),
                param("mode", ValueType::String, "mode", std::string("fast")).one_of({"fast", "exact"})};
    f.fn = [](FunctionCall& c) -> Value { return c.get_double("x") * c.get_double("factor"); };
    return f;
}

TEST(FunctionRegistry, BindsDefaultsChecksRangesAndChoices) {
    auto& reg = FunctionRegistry::instance();
    reg.remove_plugin("testing_core");
    reg.add(scale_spec());
    EXPECT_THROW(reg.add(scale_spec()), PluginError);
    Scene s;
    EXPECT_EQ(std::get<double>(reg.call(s, "testing_core", "scale", {int64_t(3)}, {})), 6.0);
    EXPECT_EQ(std::get<double>(reg.call(s, "testing_core", "scale", {3.0}, {{"factor", 0.5}})), 1.5);
    EXPECT_THROW(reg.call(s, "testing_core", "scale", {3.0}, {{"factor", 11.0}}), InvalidInput);
    EXPECT_THROW(reg.call(s, "testing_core", "scale", {3.0}, {{"mode", std::string("slow")}}), InvalidInput);
    EXPECT_THROW(reg.call(s, "testing_core", "scale", {}, {}), InvalidInput);  // x required
    EXPECT_THROW(reg.call(s, "testing_core", "scale", {3.0}, {{"nope", 1.0}}), InvalidInput);
    EXPECT_THROW(reg.call(s, "testing_core", "scale", {std::string("a")}, {}), InvalidInput);
    EXPECT_THROW(reg.get("testing_core", "missing"), InvalidInput);
    // Each successful call was recorded (the failed ones not), exactly reproducible.
    auto commands = s.recorder().commands();
    ASSERT_EQ(commands.size(), 2u);
    EXPECT_EQ(commands[1]->seq, 2u);
    EXPECT_EQ(script_line(*commands[1]), "scene.plugins.testing_core.scale(x=3.0, factor=0.5, mode='fast')");
    reg.remove_plugin("testing_core");
}

TEST(FunctionRegistry, RefusesParameterNamesOfTheCallMachinery) {
    auto& reg = FunctionRegistry::instance();
    reg.remove_plugin("testing_core");
    for (const char* reserved : {"name", "plugin", "background", "progress"}) {
        FunctionSpec f = scale_spec();
        f.params.push_back(param(reserved, ValueType::String, "collides"));
        try {
            reg.add(f);
            FAIL() << "a parameter called '" << reserved << "' was registered";
        } catch (const PluginError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find("testing_core.scale"), std::string::npos) << msg;
            EXPECT_NE(msg.find(std::string("'") + reserved + "'"), std::string::npos) << msg;
            EXPECT_NE(msg.find("reserved"), std::string::npos) << msg;
        }
        EXPECT_FALSE(reg.has("testing_core", "scale"));  // nothing half-registered
    }
    FunctionSpec ok = scale_spec();
    ok.params.push_back(param("result_name", ValueType::String, "fine"));
    reg.add(ok);
    EXPECT_TRUE(reg.has("testing_core", "scale"));
    reg.remove_plugin("testing_core");
}

TEST(Value, PythonLiteralsRoundTripDoubles) {
    EXPECT_EQ(python_literal(Value(0.1)), "0.1");
    EXPECT_EQ(python_literal(Value(1.0 / 3.0)), "0.3333333333333333");
    EXPECT_EQ(python_literal(Value(std::string("it's"))), "'it\\'s'");
    EXPECT_EQ(python_literal(Value(ObjectRef{4})), "scene.object(4)");
    EXPECT_EQ(python_literal(Value(std::vector<int64_t>{1, 2})), "[1, 2]");
}

TEST(Value, DictsKeepIntsAndArraysRoundTripExactly) {
    ValueDict d{{"faces", int64_t(2000)}, {"error", 0.5}, {"method", std::string("quadric")}};
    EXPECT_EQ(python_literal(Value(d)), "{'error': 0.5, 'faces': 2000, 'method': 'quadric'}");
    const double xyz[6] = {0.1, -2.0, 3.5, 1e-300, 7.0, 8.0};
    NdArray a = NdArray::copy_of(xyz, {2, 3});
    EXPECT_EQ(a.describe(), "float64 (2, 3)");
    EXPECT_EQ(a.size(), 6u);
    EXPECT_EQ(a.values<double>()[3], 1e-300);
    EXPECT_THROW(a.values<float>(), InvalidInput);
    EXPECT_TRUE(a == NdArray::copy_of(xyz, {2, 3}));
    EXPECT_FALSE(a == NdArray::copy_of(xyz, {3, 2}));
    EXPECT_THROW(NdArray::from_bytes(DType::Int32, {3}, std::vector<std::byte>(8)), InvalidInput);
    EXPECT_EQ(parse_dtype("uint32"), DType::UInt32);
    EXPECT_THROW(parse_dtype("complex128"), InvalidInput);
    EXPECT_EQ(parse_value_type("array"), ValueType::Array);
}

TEST(FunctionRegistry, ArraysConvertToListsButMasksAreNotIndices) {
    auto& reg = FunctionRegistry::instance();
    reg.remove_plugin("testing_arrays");
    FunctionSpec f;
    f.plugin = "testing_arrays";
    f.name = "sum";
    f.changes_scene = false;
    f.params = {required_param("indices", ValueType::IntList, "indices")};
    f.fn = [](FunctionCall& c) -> Value {
        int64_t total = 0;
        for (int64_t i : std::get<std::vector<int64_t>>(c.args.at("indices"))) total += i;
        return total;
    };
    reg.add(f);
    Scene s;
    const int32_t idx[3] = {4, 5, 9};
    EXPECT_EQ(std::get<int64_t>(reg.call(s, "testing_arrays", "sum", {NdArray::copy_of(idx, {3})}, {})), 18);
    const double whole[2] = {2.0, 3.0}, half[2] = {2.0, 3.5};
    EXPECT_EQ(std::get<int64_t>(reg.call(s, "testing_arrays", "sum", {NdArray::copy_of(whole, {2})}, {})), 5);
    EXPECT_THROW(reg.call(s, "testing_arrays", "sum", {NdArray::copy_of(half, {2})}, {}), InvalidInput);
    const bool mask[3] = {true, false, true};
    try {
        reg.call(s, "testing_arrays", "sum", {NdArray::copy_of(mask, {3})}, {});
        FAIL() << "a bool mask was read as indices";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("bool mask"), std::string::npos) << e.what();
    }
    reg.remove_plugin("testing_arrays");
}

TEST(PluginManager, LoadsGoodPluginsAndRecordsEachFailure) {
    auto& pm = PluginManager::instance();
    EXPECT_EQ(pm.load_directory(std::string(OF_TEST_PLUGIN_DIR) + "/good"), 1);
    EXPECT_TRUE(pm.is_loaded("echo"));
    Scene s;
    EXPECT_EQ(std::get<double>(FunctionRegistry::instance().call(s, "echo", "add", {1.0, 2.5}, {})), 3.5);

    size_t errors_before = log().count(LogLevel::Error);
    EXPECT_EQ(pm.load_directory(std::string(OF_TEST_PLUGIN_DIR) + "/broken"), 0);
    EXPECT_EQ(pm.load_directory(std::string(OF_TEST_PLUGIN_DIR) + "/dup"), 0);
    EXPECT_EQ(log().count(LogLevel::Error), errors_before + 5);

    std::map<std::string, std::string> reasons;
    for (auto& r : pm.records())
        if (r.status == PluginStatus::Failed) reasons[r.info.name] = r.reason;
    EXPECT_NE(reasons["bad_abi"].find("ABI version"), std::string::npos);
    EXPECT_NE(reasons["throws"].find("deliberate failure"), std::string::npos);
    EXPECT_NE(reasons["no_init"].find("openflipper_plugin_init"), std::string::npos);
    EXPECT_NE(reasons["unresolved"].find("openflipper_symbol_that_does_not_exist"), std::string::npos);
    EXPECT_NE(reasons["echo"].find("already loaded"), std::string::npos);
    // The throwing plug-in's registration was rolled back; the good one still works.
    EXPECT_FALSE(FunctionRegistry::instance().has("throws", "never"));
    EXPECT_EQ(std::get<double>(FunctionRegistry::instance().call(s, "echo", "add", {1.0}, {})), 2.0);
}

TEST(InputInterceptors, HigherPriorityFirstAndConsumingStops) {
    InputInterceptors chain;
    std::vector<std::string> order;
    int low = chain.add([&](const InputEvent&) { order.push_back("low"); return false; }, -5);
    chain.add([&](const InputEvent& e) { order.push_back("high"); return e.button == MouseButton::Right; }, 10);
    chain.add([&](const InputEvent&) -> bool { throw std::runtime_error("broken"); }, 0);
    InputEvent e;
    e.type = InputEvent::Type::MousePress;
    e.button = MouseButton::Left;
    EXPECT_FALSE(chain.offer(e));
    EXPECT_EQ(order, (std::vector<std::string>{"high", "low"}));  // the broken one is logged and skipped
    e.button = MouseButton::Right;
    order.clear();
    EXPECT_TRUE(chain.offer(e));
    EXPECT_EQ(order, (std::vector<std::string>{"high"}));
    chain.remove(low);
    EXPECT_EQ(chain.size(), 2u);
    EXPECT_EQ(parse_input_type("wheel"), InputEvent::Type::Wheel);
    EXPECT_THROW(parse_input_type("double_click"), InvalidInput);
}

TEST(EventBus, PostNotifierWakesTheDrainingLoop) {
    EventBus bus;
    std::atomic<int> wakes{0};
    bus.set_post_notifier([&] { ++wakes; });
    int got = 0;
    bus.subscribe<ObjectUpdated>([&](const ObjectUpdated&) { ++got; });
    std::thread t([&] { for (int i = 0; i < 5; ++i) bus.post(ObjectUpdated{i, UpdateType::Geometry}); });
    t.join();
    EXPECT_EQ(wakes, 5);
    EXPECT_EQ(got, 0);
    EXPECT_EQ(bus.process_events(), 5u);
    EXPECT_EQ(got, 5);
    bus.set_post_notifier({});
    bus.post(ObjectUpdated{1, UpdateType::Geometry});
    EXPECT_EQ(wakes, 5);
}

TEST(PrintableText, EscapesWhatIsNotPrintableUtf8) {
    EXPECT_EQ(printable_text("plain ascii: 1.5e3"), "plain ascii: 1.5e3");
    EXPECT_EQ(printable_text("format \xde" "ascii"), "format \\xdeascii");
    EXPECT_EQ(printable_text("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82"), "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82");  // é € 🙂
    EXPECT_EQ(printable_text(std::string("a\0b\x7f", 4)), "a\\x00b\\x7f");
    EXPECT_EQ(printable_text("\xc2\x85"), "\\xc2\\x85");           // U+0085, a C1 control
    EXPECT_EQ(printable_text("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
    EXPECT_EQ(printable_text("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a UTF-16 surrogate
    EXPECT_EQ(printable_text("\xe2\x82"), "\\xe2\\x82");           // cut short
    EXPECT_EQ(printable_text("line\r\n\tnext"), "line\\r\\n\\tnext");
    EXPECT_EQ(printable_text("line\r\n\tnext", true), "line\\r\n\tnext");
}

TEST(PrintableText, FileFormatErrorsAndLogRecordsAreText) {
    const FileFormatError e("/tmp/a.ply", "line 2", "unknown format '\xde" "ascii\xff'");
    EXPECT_STREQ(e.what(), "/tmp/a.ply:line 2: unknown format '\\xdeascii\\xff'");
    std::vector<std::string> seen;
    const int id = Logger::instance().add_sink([&](const LogRecord& r) { seen.push_back(r.message); });
    Logger::instance().warning("test", "two\nlines \xff");
    Logger::instance().remove_sink(id);
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0], "two\nlines \\xff");
}

TEST(PluginManager, ReportsInterfacesThatRegisterNothing) {
    auto& pm = PluginManager::instance();
    size_t warnings_before = log().count(LogLevel::Warning);
    EXPECT_EQ(pm.load_directory(std::string(OF_TEST_PLUGIN_DIR) + "/mislabeled"), 1);  // it loads, reported
    EXPECT_TRUE(pm.is_loaded("mislabeled"));
    std::vector<std::string> problems;
    for (auto& r : pm.records())
        if (r.info.name == "mislabeled") problems = r.problems;
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0], "declares Renderer but registered no renderer");
    EXPECT_NE(problems[1].find("unknown interface 'Teleporter'"), std::string::npos);
    EXPECT_NE(problems[1].find("PostProcessor"), std::string::npos);  // lists the known ones
    EXPECT_EQ(log().count(LogLevel::Warning), warnings_before + 2);
}

TEST(PluginInterfaces, RecorderCollectsWhatRegistriesAddOnItsThread) {
    FunctionSpec f;
    f.plugin = "interfaces_test";
    f.name = "f";
    f.fn = [](FunctionCall&) -> Value { return {}; };
    Registrations outer_seen, inner_seen;
    {
        RegistrationRecorder outer;
        {
            RegistrationRecorder inner;  // the innermost collects
            FunctionRegistry::instance().add(f);
            inner_seen = inner.registrations();
        }
        note_registration("renderer", "r");
        outer_seen = outer.registrations();
    }
    note_registration("renderer", "nobody listens");
    FunctionRegistry::instance().remove_plugin("interfaces_test");
    EXPECT_EQ(inner_seen, (Registrations{{"function", {"interfaces_test.f"}}}));
    EXPECT_EQ(outer_seen, (Registrations{{"renderer", {"r"}}}));
    EXPECT_TRUE(interface_problems({"Algorithm", "Toolbox"}, inner_seen).empty());  // Toolbox: nothing to check
    EXPECT_EQ(interface_problems({"File", "Renderer"}, outer_seen),
              (std::vector<std::string>{"declares File but registered no file format"}));
}

namespace {

// A device that counts: read returns the next `per_read` axis samples, then reports itself lost.
class CountingDriver : public InputDeviceDriver {
public:
    explicit CountingDriver(int64_t total) : total_(total) {}
    void connect() override {
        if (connected_) throw std::logic_error("connected twice");
        connected_ = true;
    }
    std::vector<DeviceEvent> read(double) override {
        if (next_ >= total_) throw DeviceLost("counted to the end");
        DeviceEvent e;
        e.kind = "axis";
        e.id = next_;
        e.value = double(next_++) / double(total_);
        e.time = device_clock();
        return {e};
    }
    void disconnect() override { connected_ = false; }
    ValueDict properties() const override { return {{"next", next_}}; }

private:
    int64_t total_, next_ = 0;
    bool connected_ = false;
};

InputDeviceKind counting_kind(const std::string& name) {
    InputDeviceKind k;
    k.kind = name;
    k.description = "counts";
    k.create = [](const std::string&, const std::string&, const Args& options) {
        return std::make_unique<CountingDriver>(std::get<int64_t>(options.at("total")));
    };
    return k;
}

}  // namespace

TEST(InputDevices, AKindRegistersOnceAndItsDriverRunsItsHooks) {
    auto& registry = InputDeviceRegistry::instance();
    Registrations seen;
    {
        RegistrationRecorder recorder;
        registry.add(counting_kind("core_test_counter"));
        seen = recorder.registrations();
    }
    EXPECT_EQ(seen, (Registrations{{"device kind", {"core_test_counter"}}}));
    EXPECT_TRUE(interface_problems({"InputDevice"}, seen).empty());
    EXPECT_EQ(interface_problems({"InputDevice"}, {}),
              (std::vector<std::string>{"declares InputDevice but registered no device kind"}));
    EXPECT_THROW(registry.add(counting_kind("core_test_counter")), InvalidInput);
    InputDeviceKind nameless = counting_kind("");
    EXPECT_THROW(registry.add(nameless), InvalidInput);
    EXPECT_EQ(registry.find("core_test_no_such_kind"), nullptr);

    const InputDeviceKind* kind = registry.find("core_test_counter");
    ASSERT_NE(kind, nullptr);
    auto driver = kind->create("", "counter", Args{{"total", int64_t(3)}});
    driver->connect();
    double before = device_clock();
    for (int64_t i = 0; i < 3; ++i) {
        auto events = driver->read(0.1);
        ASSERT_EQ(events.size(), 1u);
        EXPECT_EQ(events[0].id, i);
        EXPECT_DOUBLE_EQ(events[0].value, double(i) / 3.0);
        EXPECT_GE(events[0].time, before);
    }
    EXPECT_THROW(driver->read(0.1), DeviceLost);
    EXPECT_EQ(std::get<int64_t>(driver->properties().at("next")), 3);
    driver->disconnect();
}

TEST(InputDevices, DeviceEventsReachCppSubscribersAsTheStruct) {
    EventBus bus;
    std::vector<DeviceEvent> got;
    bus.subscribe<DeviceEvent>([&](const DeviceEvent& e) { got.push_back(e); });
    DeviceEvent e;
    e.kind = "pose";
    e.device = "tracker";
    e.position = std::array<double, 3>{1, 2, 3};
    e.orientation = {1, 0, 0, 0};
    bus.post(e);
    EXPECT_TRUE(got.empty());  // queued until the owning thread drains it
    EXPECT_EQ(bus.process_events(), 1u);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].device, "tracker");
    EXPECT_EQ(*got[0].position, (std::array<double, 3>{1, 2, 3}));
}

namespace {

std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

struct TempFolder {
    std::filesystem::path path;
    TempFolder() {
        std::string t = (std::filesystem::temp_directory_path() / "of-atomic-XXXXXX").string();
        path = ::mkdtemp(t.data());
    }
    ~TempFolder() { std::filesystem::remove_all(path); }
};

}  // namespace

TEST(AtomicWrite, TheTemporaryIsAFreshFileWithARandomShortNameBesideTheTarget) {
    TempFolder dir;
    const std::string target = (dir.path / "out.off").string();
    std::set<std::string> names;
    for (int i = 0; i < 3; ++i) {
        write_atomically(target, [&](const std::string& tmp) {
            struct stat st {};
            ASSERT_EQ(::lstat(tmp.c_str(), &st), 0);
            EXPECT_TRUE(S_ISREG(st.st_mode));  // created, not a symlink
            EXPECT_EQ(st.st_size, 0);
            EXPECT_EQ(st.st_nlink, 1u);
            EXPECT_EQ(std::filesystem::path(tmp).parent_path(), dir.path);
            EXPECT_LT(std::filesystem::path(tmp).filename().string().size(), 32u);
            EXPECT_EQ(atomic_write_target(tmp), target);
            names.insert(tmp);
            write_text(tmp, "take " + std::to_string(i));
        });
    }
    EXPECT_EQ(names.size(), 3u);
    EXPECT_EQ(read_text(target), "take 2");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), {}), 1);  // no temporary left
    EXPECT_EQ(atomic_write_target(*names.begin()), *names.begin());  // forgotten once done
}

TEST(AtomicWrite, APlantedSymlinkOfTheOldTemporaryNameIsNotFollowed) {
    TempFolder dir;
    const std::string target = (dir.path / "out.off").string(), victim = (dir.path / "victim").string();
    write_text(victim, "precious");
    std::filesystem::create_symlink(victim, target + ".of-tmp");
    write_atomically(target, [&](const std::string& tmp) { write_text(tmp, "mesh"); });
    EXPECT_EQ(read_text(victim), "precious");
    EXPECT_EQ(read_text(target), "mesh");
    EXPECT_FALSE(std::filesystem::is_symlink(target));
}

TEST(AtomicWrite, AFailedWriteLeavesTheTargetAndRemovesTheTemporary) {
    TempFolder dir;
    const std::string target = (dir.path / "out.off").string();
    write_text(target, "old");
    EXPECT_THROW(write_atomically(target,
                                  [&](const std::string& tmp) {
                                      write_text(tmp, "half");
                                      throw FileSystemError(tmp, ENOSPC, "cannot write the file");
                                  }),
                 FileSystemError);
    EXPECT_EQ(read_text(target), "old");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), {}), 1);
    try {  // an error a writer reports on the temporary names the target
        write_atomically(target, [&](const std::string& tmp) { throw FileSystemError(tmp, ENOSPC, "cannot write the file"); });
    } catch (const FileSystemError& e) {
        EXPECT_EQ(e.path(), target);
        EXPECT_EQ(e.code(), ENOSPC);
    }
}

TEST(AtomicWrite, ATemporaryReplacedDuringTheWriteIsNotPublished) {
    TempFolder dir;
    const std::string target = (dir.path / "out.off").string(), victim = (dir.path / "victim").string();
    write_text(victim, "precious");
    EXPECT_THROW(write_atomically(target,
                                  [&](const std::string& tmp) {
                                      std::filesystem::remove(tmp);
                                      std::filesystem::create_symlink(victim, tmp);
                                  }),
                 FileSystemError);
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(target)));
    EXPECT_EQ(read_text(victim), "precious");
}

TEST(BackupStore, AChangeWorkedOutOnACloneIsNotAppliedOverEditsMadeWhileItRan) {
    Scene scene;
    MeshArrays a;
    a.points = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    a.face_indices = {0, 1, 2};
    a.face_offsets = {0, 3};
    const ObjectId id = scene.add(build_triangle_mesh(a));
    auto& mesh = *as_triangle_mesh(&scene.object(id));
    auto move_first_point = [&](DataObject& work) { as_triangle_mesh(&work)->mesh().point(OpenMesh::VertexHandle(0))[0] = 5; };
    EXPECT_THROW(scene.backups().apply(mesh, "test.move", UpdateType::Geometry,
                                       [&](DataObject& work) {
                                           move_first_point(work);
                                           mesh.mesh().point(OpenMesh::VertexHandle(1))[1] = 7;  // an edit meanwhile
                                           scene.updated(id, UpdateType::Geometry);
                                       }),
                 ConcurrentChangeError);
    EXPECT_EQ(mesh.mesh().point(OpenMesh::VertexHandle(0))[0], 0);  // the result was dropped,
    EXPECT_EQ(mesh.mesh().point(OpenMesh::VertexHandle(1))[1], 7);  // the edit kept
    EXPECT_EQ(scene.backups().undo_count(id), 0u);
    // Without an edit meanwhile the result is applied, with an undo step.
    scene.backups().apply(mesh, "test.move", UpdateType::Geometry, move_first_point);
    EXPECT_EQ(mesh.mesh().point(OpenMesh::VertexHandle(0))[0], 5);
    EXPECT_EQ(scene.backups().undo_count(id), 1u);
}
