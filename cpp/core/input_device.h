#pragma once
// The C++ half of the InputDevice plug-in interface. The Python half
// (openflipper/devices/device.py) runs every device: its thread, reconnects,
// filters, recording, the registry and the event bus. A C++ device kind is
// an InputDeviceKind its plug-in registers from init; Python lists it with
// the Python kinds and calls its driver's hooks on the device thread, as it
// calls a Python kind's: connect, read, disconnect.
#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "openflipper/core/function_registry.h"

namespace of {

// One timestamped sample (the fields of Python's DeviceEvent, which documents
// the kinds "button", "axis", "pose", "motion"). It travels on the event bus
// under this name, so C++ subscribers read it as this struct.
struct DeviceEvent {
    static constexpr const char* kName = "DeviceEvent";
    std::string kind;
    double time = 0;  // the device's clock, else the host's steady clock (seconds)
    std::string device;
    int64_t id = 0;
    double value = 0;
    std::optional<std::array<double, 3>> position;
    std::vector<double> orientation;  // pose: w x y z; motion: rx ry rz
    double received = 0;              // host steady clock at arrival; 0: stamped by the device thread
};

// The host's clock for DeviceEvent::time and received (Python's time.monotonic()).
double device_clock();

// connect: the device is not there (yet); the thread retries.
struct DeviceUnavailable : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// read: the device went away while open; the thread reconnects.
struct DeviceLost : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One open device. Its hooks are called from the device's thread only, with
// Python's lock released, so a blocking read stops no one else.
class InputDeviceDriver {
public:
    virtual ~InputDeviceDriver() = default;
    virtual void connect() = 0;                                        // throws DeviceUnavailable
    virtual std::vector<DeviceEvent> read(double timeout_seconds) = 0;  // waits at most that; throws DeviceLost
    virtual void disconnect() = 0;                                     // after every connection, also a lost one
    // What the device reports about itself (a protocol version, a serial number).
    virtual ValueDict properties() const { return {}; }
};

struct FoundDevice {
    std::string address, name, detail;
};

struct InputDeviceKind {
    std::string kind;  // unique among C++ and Python kinds: "spacenav"
    std::string description;
    std::string plugin;  // set by PluginContext::add_input_device
    // Empty when the kind can run here, else why not ("libspnav is not installed").
    std::function<std::string()> unavailable_reason;
    std::function<std::vector<FoundDevice>()> discover;
    // A driver for address; options are the kind's own keyword arguments
    // (throws InvalidInput naming an unknown or bad one).
    std::function<std::unique_ptr<InputDeviceDriver>(const std::string& address, const std::string& name,
                                                     const Args& options)>
        create;
};

class InputDeviceRegistry {
public:
    static InputDeviceRegistry& instance();
    void add(InputDeviceKind kind);  // throws InvalidInput for a duplicate or an incomplete kind
    // nullptr when unknown. Kinds live as long as the process (plug-ins are not unloaded before exit).
    const InputDeviceKind* find(const std::string& kind) const;
    std::vector<const InputDeviceKind*> kinds() const;

private:
    mutable std::mutex mutex_;
    std::vector<std::unique_ptr<InputDeviceKind>> kinds_;
};

}  // namespace of
