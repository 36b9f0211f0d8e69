#include "openflipper/core/input_event.h"

#include <algorithm>
#include <array>
#include <exception>

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"

namespace of {

namespace {
constexpr std::array<std::pair<InputEvent::Type, const char*>, 6> kTypes{{
    {InputEvent::Type::MousePress, "mouse_press"},
    {InputEvent::Type::MouseRelease, "mouse_release"},
    {InputEvent::Type::MouseMove, "mouse_move"},
    {InputEvent::Type::Wheel, "wheel"},
    {InputEvent::Type::KeyPress, "key_press"},
    {InputEvent::Type::KeyRelease, "key_release"},
}};
}  // namespace

const char* input_type_name(InputEvent::Type t) {
    for (auto& [type, name] : kTypes)
        if (type == t) return name;
    return "unknown";
}

InputEvent::Type parse_input_type(const std::string& s) {
    std::string valid;
    for (auto& [type, name] : kTypes) {
        if (s == name) return type;
        valid += (valid.empty() ? "" : ", ") + std::string(name);
    }
    throw InvalidInput("input event type '" + s + "' is not one of " + valid);
}

MouseButton parse_mouse_button(const std::string& s) {
    if (s == "left") return MouseButton::Left;
    if (s == "right") return MouseButton::Right;
    if (s == "middle") return MouseButton::Middle;
    if (s.empty() || s == "none") return MouseButton::None;
    throw InvalidInput("mouse button '" + s + "' is not one of left, middle, right, none");
}

const char* mouse_button_name(MouseButton b) {
    switch (b) {
        case MouseButton::Left: return "left";
        case MouseButton::Right: return "right";
        case MouseButton::Middle: return "middle";
        case MouseButton::None: break;
    }
    return "none";
}

int InputInterceptors::add(Interceptor fn, int priority) {
    std::lock_guard lock(mutex_);
    int id = next_id_++;
    auto at = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& x) { return x.priority < priority; });
    entries_.insert(at, Entry{id, priority, std::move(fn)});
    return id;
}

void InputInterceptors::remove(int id) {
    std::lock_guard lock(mutex_);
    std::erase_if(entries_, [id](const Entry& e) { return e.id == id; });
}

bool InputInterceptors::offer(const InputEvent& event) const {
    std::vector<Entry> chain;
    {
        std::lock_guard lock(mutex_);
        chain = entries_;
    }
    // Outside the lock: an interceptor may add or remove interceptors.
    for (auto& e : chain) {
        try {
            if (e.fn(event)) return true;
        } catch (const std::exception& ex) {
            log().error("input", std::string("an input interceptor failed on ") + input_type_name(event.type) + ": " + ex.what());
        }
    }
    return false;
}

size_t InputInterceptors::size() const {
    std::lock_guard lock(mutex_);
    return entries_.size();
}

InputInterceptors& input_interceptors() {
    static InputInterceptors instance;
    return instance;
}

}  // namespace of
