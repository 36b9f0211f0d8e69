#pragma once
// InputEvent and the interceptor chain: mouse, wheel and key input for a
// view, from a person (the app's viewports), a script (View.send_input) or
// a device mapped to mouse and keys. Before a view handles an event
// (navigation, selection tools), every interceptor sees it in priority
// order and may consume it: the event then goes no further.
//
// Key codes and modifier bits have Qt's values, so the app passes Qt's
// through unchanged; the core itself knows nothing of Qt.
#include <functional>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace of {

enum class MouseButton { None = 0, Left = 1, Right = 2, Middle = 4 };  // Qt::MouseButton values

namespace modifier {
constexpr unsigned kShift = 0x02000000, kCtrl = 0x04000000, kAlt = 0x08000000;  // Qt::KeyboardModifier values
}
namespace key {
constexpr int kLeft = 0x01000012, kUp = 0x01000013, kRight = 0x01000014, kDown = 0x01000015;  // Qt::Key values
constexpr int kPlus = 0x2b, kEqual = 0x3d, kMinus = 0x2d, kA = 0x41;
}

struct InputEvent {
    enum class Type { MousePress, MouseRelease, MouseMove, Wheel, KeyPress, KeyRelease };
    Type type = Type::MouseMove;
    int viewport = 0;           // which viewport of the view
    double x = 0, y = 0;        // viewport pixels, (0, 0) top-left
    MouseButton button = MouseButton::None;  // the one that changed (press / release)
    unsigned buttons = 0;       // held buttons (MouseButton bits)
    unsigned modifiers = 0;     // modifier:: bits
    int key = 0;                // key:: / Qt::Key code
    double wheel_steps = 0;     // positive: away from the user
    std::string source = "mouse";  // "mouse", "keyboard", "script" or "device:<name>"
};

const char* input_type_name(InputEvent::Type t);          // "mouse_press", ...
InputEvent::Type parse_input_type(const std::string& s);  // throws InvalidInput naming the valid ones
MouseButton parse_mouse_button(const std::string& s);     // "left", "middle", "right", "" (none)
const char* mouse_button_name(MouseButton b);

// Process-wide: plug-ins register once and see the input of every view.
class InputInterceptors {
public:
    using Interceptor = std::function<bool(const InputEvent&)>;  // true: consumed

    // Higher priority first; equal priorities in registration order. Returns an id.
    int add(Interceptor fn, int priority = 0);
    void remove(int id);
    // Offers the event to each interceptor until one consumes it; true if one did.
    // An interceptor that throws is logged and skipped.
    bool offer(const InputEvent& event) const;
    size_t size() const;

private:
    struct Entry {
        int id, priority;
        Interceptor fn;
    };
    mutable std::mutex mutex_;
    std::vector<Entry> entries_;
    int next_id_ = 1;
};

InputInterceptors& input_interceptors();

}  // namespace of
