#include "spacenav_driver.h"

#include <poll.h>
#include <spnav.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <mutex>
#include <optional>

namespace of::spacenav {

namespace {

std::mutex in_use;  // libspnav: one connection per process
bool taken = false;

// libspnav reads the socket's path from $SPNAV_SOCKET in spnav_open; set it
// for that call only. Python's os.environ is not changed, only the C environment.
class SocketOverride {
public:
    explicit SocketOverride(const std::string& path) : active_(!path.empty()) {
        if (!active_) return;
        if (const char* old = std::getenv("SPNAV_SOCKET")) saved_ = old;
        setenv("SPNAV_SOCKET", path.c_str(), 1);
    }
    ~SocketOverride() {
        if (!active_) return;
        if (saved_) setenv("SPNAV_SOCKET", saved_->c_str(), 1);
        else unsetenv("SPNAV_SOCKET");
    }

private:
    bool active_;
    std::optional<std::string> saved_;
};

}  // namespace

SpaceNavigatorDriver::SpaceNavigatorDriver(std::string address, std::string name, double full_scale)
    : address_(std::move(address)), name_(std::move(name)), full_scale_(full_scale) {
    if (!(full_scale_ > 0)) throw InvalidInput("spacenav: full_scale must be > 0, got " + std::to_string(full_scale_));
}

SpaceNavigatorDriver::~SpaceNavigatorDriver() { release(); }

void SpaceNavigatorDriver::connect() {
    {
        std::lock_guard lock(in_use);
        if (taken) throw DeviceUnavailable(name_ + ": libspnav holds one connection per process and another spacenav device has it");
        taken = holds_connection_ = true;
    }
    int opened;
    {
        SocketOverride socket_path(address_);
        opened = spnav_open();
    }
    if (opened == -1) {
        release();
        throw DeviceUnavailable(name_ + ": no spacenavd at " + (address_.empty() ? std::string("the default socket") : address_));
    }
    protocol_ = spnav_protocol();
    if (protocol_ >= 1) {
        spnav_client_name("openflipper");
        spnav_evmask(SPNAV_EVMASK_MOTION | SPNAV_EVMASK_BUTTON);
    }
}

void SpaceNavigatorDriver::disconnect() { release(); }

void SpaceNavigatorDriver::release() {
    if (!holds_connection_) return;
    spnav_close();
    std::lock_guard lock(in_use);
    taken = holds_connection_ = false;
}

std::vector<DeviceEvent> SpaceNavigatorDriver::read(double timeout_seconds) {
    std::vector<DeviceEvent> out;
    pollfd p{spnav_fd(), POLLIN, 0};
    if (p.fd < 0) throw DeviceLost(name_ + ": libspnav has no connection");
    int ready = poll(&p, 1, int(timeout_seconds * 1000));
    if (ready < 0) {
        if (errno == EINTR) return out;
        throw DeviceLost(name_ + ": polling spacenavd failed");
    }
    if (ready == 0) return out;
    char byte;
    ssize_t peeked = recv(p.fd, &byte, 1, MSG_PEEK | MSG_DONTWAIT);  // tells an orderly close from "no event yet"
    if (peeked == 0 || (p.revents & (POLLHUP | POLLERR))) throw DeviceLost(name_ + ": spacenavd closed the connection");
    if (peeked < 0) return out;
    auto clamp = [this](int v) { return std::clamp(v / full_scale_, -1.0, 1.0); };
    spnav_event ev;
    while (spnav_poll_event(&ev)) {
        DeviceEvent e;
        e.device = name_;
        e.time = e.received = device_clock();
        if (ev.type == SPNAV_EVENT_MOTION) {
            const auto& m = ev.motion;
            e.kind = "motion";
            e.position = std::array<double, 3>{clamp(m.x), clamp(m.y), -clamp(m.z)};
            e.orientation = {clamp(m.rx), clamp(m.ry), -clamp(m.rz)};
        } else if (ev.type == SPNAV_EVENT_BUTTON) {
            e.kind = "button";
            e.id = ev.button.bnum;
            e.value = ev.button.press ? 1.0 : 0.0;
        } else {
            ++other_events_;
            continue;
        }
        out.push_back(std::move(e));
    }
    return out;
}

ValueDict SpaceNavigatorDriver::properties() const {
    return {{"protocol", int64_t(protocol_)}, {"full_scale", full_scale_}, {"other_events", int64_t(other_events_)}};
}

}  // namespace of::spacenav
