#include "navigation.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

namespace ofapp {

namespace {
thread_local const std::string* synthetic_source = nullptr;
std::string source_of(const QInputEvent&, const char* person) { return synthetic_source ? *synthetic_source : person; }
}  // namespace

SyntheticSource::SyntheticSource(const std::string& source) : source_(source), previous_(synthetic_source) { synthetic_source = &source_; }
SyntheticSource::~SyntheticSource() { synthetic_source = previous_; }

of::InputEvent input_event(of::InputEvent::Type type, const QMouseEvent& e, int viewport, QPointF pos) {
    of::InputEvent out;
    out.type = type;
    out.viewport = viewport;
    out.x = pos.x();
    out.y = pos.y();
    out.button = of::MouseButton(int(e.button()));
    out.buttons = unsigned(e.buttons().toInt());
    out.modifiers = unsigned(e.modifiers().toInt());
    out.source = source_of(e, "mouse");
    return out;
}

of::InputEvent input_event(const QWheelEvent& e, int viewport, QPointF pos) {
    of::InputEvent out;
    out.type = of::InputEvent::Type::Wheel;
    out.viewport = viewport;
    out.x = pos.x();
    out.y = pos.y();
    out.buttons = unsigned(e.buttons().toInt());
    out.modifiers = unsigned(e.modifiers().toInt());
    out.wheel_steps = e.angleDelta().y() / 120.0;
    out.source = source_of(e, "mouse");
    return out;
}

of::InputEvent input_event(of::InputEvent::Type type, const QKeyEvent& e, int viewport) {
    of::InputEvent out;
    out.type = type;
    out.viewport = viewport;
    out.key = e.key();
    out.modifiers = unsigned(e.modifiers().toInt());
    out.source = source_of(e, "keyboard");
    return out;
}

}  // namespace ofapp
