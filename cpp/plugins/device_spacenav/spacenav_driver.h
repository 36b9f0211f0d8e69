#pragma once
// The "spacenav" device: spacenavd's stream through libspnav. The address is
// the daemon's socket (empty: libspnav's own choice, $SPNAV_SOCKET or
// /var/run/spnav.sock). Motion is one "motion" event per report, translation
// and rotation each divided by full_scale (the deflection at the stops,
// about 350 for a SpaceNavigator) and clamped to [-1, 1], in the view's frame
// (x right, y up, z towards the viewer: spacenavd's z is negated). Buttons
// are "button" events. The daemon has no clock: time is the host's.
// libspnav keeps one connection per process, so one device at a time.
#include <string>

#include "openflipper/core/errors.h"
#include "openflipper/core/input_device.h"

namespace of::spacenav {

class SpaceNavigatorDriver final : public InputDeviceDriver {
public:
    SpaceNavigatorDriver(std::string address, std::string name, double full_scale);
    ~SpaceNavigatorDriver() override;
    void connect() override;
    std::vector<DeviceEvent> read(double timeout_seconds) override;
    void disconnect() override;
    ValueDict properties() const override;

private:
    void release();  // disconnect's work, also run by the destructor

    std::string address_, name_;
    double full_scale_;
    bool holds_connection_ = false;
    int protocol_ = -1;
    long other_events_ = 0;
};

}  // namespace of::spacenav
