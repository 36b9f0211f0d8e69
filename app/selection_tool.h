#pragma once
// SelectionTool: the mouse side of interactive selection. The toolbar sets
// primitive, metaphor and mode; the viewport forwards left-button events
// (in viewport pixels, top-left origin) while a metaphor is active:
//   lassos: press, drag the outline, release -> one request with the polygon
//   sphere: press / drag -> a request per step at the cursor; wheel: radius
//   toggle, flood fill, boundary, component: click -> a request at the point
// Ctrl inverts the mode to deselect. Requests go to a handler (the app runs
// them through scene.select, so they are logged like scripted ones).
#include <QObject>
#include <QPointF>
#include <QString>
#include <functional>
#include <optional>
#include <vector>

class QPainter;

namespace ofapp {

struct SelectionRequest {
    int viewport = 0;
    QString primitive, metaphor, mode;
    std::vector<QPointF> polygon;   // lassos
    std::optional<QPointF> point;   // the others
    double radius = 0, max_angle = 30;
};

class SelectionTool : public QObject {
    Q_OBJECT
public:
    using Handler = std::function<void(const SelectionRequest&)>;
    explicit SelectionTool(QObject* parent = nullptr) : QObject(parent) {}

    void set_handler(Handler h) { handler_ = std::move(h); }
    void set_tool(const QString& primitive, const QString& metaphor);  // empty metaphor: navigation
    void set_mode(const QString& mode) { mode_ = mode; }                // select | deselect | toggle
    void set_radius(double r);
    void set_max_angle(double a) { max_angle_ = a; }
    bool active() const { return !metaphor_.isEmpty(); }
    const QString& primitive() const { return primitive_; }
    const QString& metaphor() const { return metaphor_; }
    const QString& mode() const { return mode_; }
    double radius() const { return radius_; }
    double max_angle() const { return max_angle_; }
    bool is_lasso() const { return metaphor_.endsWith("lasso"); }

    // Mouse input in viewport pixels; ctrl: deselect.
    void press(int viewport, QPointF p, bool ctrl);
    void move(int viewport, QPointF p);
    void release(int viewport, QPointF p);
    void hover(int viewport, QPointF p);
    void wheel(double steps);  // sphere radius x 1.1 per step

    // Overlay in viewport pixels; px_per_unit converts the sphere radius.
    void paint(QPainter& painter, int viewport, double px_per_unit) const;

Q_SIGNALS:
    void changed();      // repaint the overlay
    void tool_changed();

private:
    SelectionRequest base(int viewport) const;
    void emit_point(int viewport, QPointF p);

    Handler handler_;
    QString primitive_ = "face", metaphor_, mode_ = "select";
    double radius_ = 0.05, max_angle_ = 30;
    bool pressed_ = false, ctrl_ = false;
    int viewport_ = -1;
    std::vector<QPointF> polygon_;
    QPointF cursor_, last_emit_;
    int cursor_viewport_ = -1;
};

}  // namespace ofapp
