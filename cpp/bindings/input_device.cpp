// C++ device kinds for the Python device runtime (openflipper/devices/cpp_kinds.py),
// and DeviceEvent between the event bus and Python.
#include <pybind11/stl.h>

#include "openflipper/bindings/bindings.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/input_device.h"
#include "openflipper/core/scene.h"

namespace of::py_bind {

namespace {

// A driver with a lock: the device thread calls it, close() may come from another thread.
class DriverHandle {
public:
    explicit DriverHandle(std::unique_ptr<InputDeviceDriver> d) : driver_(std::move(d)) {}
    void connect() {
        py::gil_scoped_release nogil;
        std::lock_guard lock(mutex_);
        driver_->connect();
    }
    std::vector<DeviceEvent> read(double timeout) {
        if (!(timeout >= 0) || timeout > 3600) throw InvalidInput("read: timeout must be in [0, 3600] s, got " + std::to_string(timeout));
        py::gil_scoped_release nogil;
        std::lock_guard lock(mutex_);
        return driver_->read(timeout);
    }
    void disconnect() {
        py::gil_scoped_release nogil;
        std::lock_guard lock(mutex_);
        driver_->disconnect();
    }
    ValueDict properties() {
        std::lock_guard lock(mutex_);
        return driver_->properties();
    }

private:
    std::mutex mutex_;
    std::unique_ptr<InputDeviceDriver> driver_;
};

const InputDeviceKind& kind_named(const std::string& name) {
    if (const auto* k = InputDeviceRegistry::instance().find(name)) return *k;
    throw InvalidInput("no C++ device kind '" + name + "'");
}

DeviceEvent event_from_python(const py::handle& e) {
    DeviceEvent out;
    out.kind = e.attr("kind").cast<std::string>();
    out.time = e.attr("time").cast<double>();
    out.device = e.attr("device").cast<std::string>();
    out.id = e.attr("id").cast<int64_t>();
    out.value = e.attr("value").cast<double>();
    if (!e.attr("position").is_none()) out.position = e.attr("position").cast<std::array<double, 3>>();
    if (!e.attr("orientation").is_none()) out.orientation = e.attr("orientation").cast<std::vector<double>>();
    out.received = e.attr("received").cast<double>();
    return out;
}

}  // namespace

py::object device_event_to_python(const DeviceEvent& e) {
    static const py::handle cls = py::object(py::module_::import("openflipper.devices.events").attr("DeviceEvent")).release();
    py::object position = py::none();
    if (e.position) position = py::make_tuple((*e.position)[0], (*e.position)[1], (*e.position)[2]);
    py::object orientation = py::none();
    if (!e.orientation.empty()) {
        py::tuple t(e.orientation.size());
        for (size_t i = 0; i < e.orientation.size(); ++i) t[i] = e.orientation[i];
        orientation = t;
    }
    return cls(e.kind, e.time, e.device, e.id, e.value, position, orientation, e.received);
}

void bind_input_device(py::module_& m) {
    py::register_exception<DeviceUnavailable>(m, "DeviceUnavailableError", PyExc_RuntimeError);
    py::register_exception<DeviceLost>(m, "DeviceLostError", PyExc_RuntimeError);

    m.def("device_kinds",
          [] {
              py::list out;
              for (const auto* k : InputDeviceRegistry::instance().kinds()) {
                  py::dict d;
                  d["kind"] = k->kind;
                  d["description"] = k->description;
                  d["plugin"] = k->plugin;
                  out.append(d);
              }
              return out;
          },
          "The device kinds C++ plug-ins registered: kind, description, plugin.");
    m.def("device_kind_unavailable_reason",
          [](const std::string& kind) {
              const auto& k = kind_named(kind);
              return k.unavailable_reason ? k.unavailable_reason() : std::string();
          },
          "Empty when a C++ device kind can run here, else why not.");
    m.def("device_kind_discover",
          [](const std::string& kind) {
              const auto& k = kind_named(kind);
              std::vector<std::tuple<std::string, std::string, std::string>> out;
              if (k.discover)
                  for (const auto& f : k.discover()) out.emplace_back(f.address, f.name, f.detail);
              return out;
          },
          "(address, name, detail) of each device of a C++ kind found here.");

    py::class_<DriverHandle, std::shared_ptr<DriverHandle>>(m, "DeviceDriver",
                                                           "A C++ device kind's driver: its hooks, called by the device thread.")
        .def("connect", &DriverHandle::connect)
        .def("read", [](DriverHandle& d, double timeout) {
                 py::list out;
                 for (const auto& e : d.read(timeout)) out.append(device_event_to_python(e));
                 return out;
             }, py::arg("timeout"))
        .def("disconnect", &DriverHandle::disconnect)
        .def_property_readonly("properties", [](DriverHandle& d) { return from_value(Value(d.properties()), nullptr); });
    m.def("create_device_driver",
          [](const std::string& kind, const std::string& address, const std::string& name, py::dict options) {
              Args args;
              for (auto [key, value] : options) args[py::str(key)] = to_value(value);
              return std::make_shared<DriverHandle>(kind_named(kind).create(address, name, args));
          },
          py::arg("kind"), py::arg("address"), py::arg("name"), py::arg("options"),
          "A driver of a C++ device kind (options: the kind's own keyword arguments).");
    m.def("post_device_event",
          [](Scene& scene, py::handle event) { scene.events().post(event_from_python(event)); },
          py::arg("scene"), py::arg("event"),
          "Queues a DeviceEvent on the scene's bus, where C++ subscribers read it as of::DeviceEvent.");
}

}  // namespace of::py_bind
