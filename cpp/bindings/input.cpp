// Bindings of cpp/core/input_event.h (InputEvent, the interceptor chain) and
// of the navigation that handles what no interceptor consumed.
#include <pybind11/functional.h>

#include "openflipper/bindings/bindings.h"
#include "openflipper/core/input_event.h"
#ifdef OF_HAVE_scenegraph
#include "openflipper/scenegraph/navigation.h"
#endif

namespace of::py_bind {

namespace {

unsigned parse_modifiers(const std::string& s) {
    unsigned m = 0;
    size_t start = 0;
    while (start <= s.size()) {
        size_t end = s.find('+', start);
        std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (part == "shift") m |= modifier::kShift;
        else if (part == "ctrl") m |= modifier::kCtrl;
        else if (part == "alt") m |= modifier::kAlt;
        else if (!part.empty()) throw InvalidInput("modifier '" + part + "' is not one of shift, ctrl, alt (join them with '+')");
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return m;
}

std::string modifier_names(unsigned m) {
    std::string s;
    for (auto [bit, name] : {std::pair{modifier::kShift, "shift"}, {modifier::kCtrl, "ctrl"}, {modifier::kAlt, "alt"}})
        if (m & bit) {
            if (!s.empty()) s += '+';
            s += name;
        }
    return s;
}

}  // namespace

void bind_input(py::module_& m) {
    py::class_<InputEvent>(m, "InputEvent",
                           "Mouse, wheel or key input for a view: what interceptors see before the view handles it.")
        .def(py::init([](const std::string& type, int viewport, double x, double y, const std::string& button,
                         const std::string& modifiers, int key, double wheel_steps, const std::string& source) {
                 InputEvent e;
                 e.type = parse_input_type(type);
                 e.viewport = viewport;
                 e.x = x;
                 e.y = y;
                 e.button = parse_mouse_button(button);
                 e.modifiers = parse_modifiers(modifiers);
                 e.key = key;
                 e.wheel_steps = wheel_steps;
                 e.source = source;
                 return e;
             }),
             py::arg("type"), py::arg("viewport") = 0, py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("button") = "",
             py::arg("modifiers") = "", py::arg("key") = 0, py::arg("wheel_steps") = 0.0, py::arg("source") = "script",
             "type: mouse_press, mouse_release, mouse_move, wheel, key_press, key_release; x, y in viewport pixels "
             "(top-left origin); button: left, middle, right; modifiers: e.g. 'shift+ctrl'; key: a Qt::Key code.")
        .def_property_readonly("type", [](const InputEvent& e) { return std::string(input_type_name(e.type)); })
        .def_readwrite("viewport", &InputEvent::viewport)
        .def_readwrite("x", &InputEvent::x)
        .def_readwrite("y", &InputEvent::y)
        .def_property("button", [](const InputEvent& e) { return std::string(mouse_button_name(e.button)); },
                      [](InputEvent& e, const std::string& b) { e.button = parse_mouse_button(b); })
        .def_readwrite("buttons", &InputEvent::buttons, "Held buttons as bits (left 1, right 2, middle 4).")
        .def_property("modifiers", [](const InputEvent& e) { return modifier_names(e.modifiers); },
                      [](InputEvent& e, const std::string& s) { e.modifiers = parse_modifiers(s); })
        .def_readwrite("key", &InputEvent::key)
        .def_readwrite("wheel_steps", &InputEvent::wheel_steps)
        .def_readwrite("source", &InputEvent::source, "'mouse', 'keyboard', 'script' or 'device:<name>'.")
        .def("__repr__", [](const InputEvent& e) {
            std::string s = "<InputEvent " + std::string(input_type_name(e.type)) + " viewport " + std::to_string(e.viewport);
            if (e.type == InputEvent::Type::KeyPress || e.type == InputEvent::Type::KeyRelease) s += " key " + std::to_string(e.key);
            else s += " at (" + std::to_string(e.x) + ", " + std::to_string(e.y) + ")";
            if (e.button != MouseButton::None) s += " " + std::string(mouse_button_name(e.button));
            return s + " from " + e.source + ">";
        });

    m.def("add_input_interceptor",
          [](py::function fn, int priority) {
              auto held = std::shared_ptr<py::object>(new py::object(fn), [](py::object* o) {
                  if (!Py_IsInitialized()) return;
                  py::gil_scoped_acquire gil;
                  delete o;
              });
              return input_interceptors().add([held](const InputEvent& e) {
                  py::gil_scoped_acquire gil;
                  return bool(py::bool_((*held)(e)));
              }, priority);
          },
          py::arg("fn"), py::arg("priority") = 0, "fn(InputEvent) -> True to consume; higher priority first. Returns an id.");
    m.def("remove_input_interceptor", [](int id) { input_interceptors().remove(id); });
    m.def("offer_input", [](const InputEvent& e) { return input_interceptors().offer(e); },
          "Offers the event to the interceptors; True when one consumed it.");
    m.def("input_interceptor_count", [] { return input_interceptors().size(); });

#ifdef OF_HAVE_scenegraph
    py::class_<Navigator>(m, "Navigator", "Mouse and key navigation of a camera (the app's, for headless views).")
        .def(py::init<>())
        .def("handle", &Navigator::handle, py::arg("camera"), py::arg("event"),
             "Applies the event to the camera; True when it changed it (or started / ended a drag).")
        .def_property_readonly("dragging", [](const Navigator& n) {
            switch (n.dragging()) {
                case DragKind::Orbit: return "orbit";
                case DragKind::Pan: return "pan";
                case DragKind::Zoom: return "zoom";
                case DragKind::None: break;
            }
            return "";
        });
#endif
}

}  // namespace of::py_bind
