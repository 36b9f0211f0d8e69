#include "selection_tool.h"

#include <QLineF>
#include <QPainter>
#include <QPolygonF>
#include <cmath>

namespace ofapp {

void SelectionTool::set_tool(const QString& primitive, const QString& metaphor) {
    primitive_ = primitive;
    metaphor_ = metaphor;
    pressed_ = false;
    polygon_.clear();
    Q_EMIT tool_changed();
    Q_EMIT changed();
}

void SelectionTool::set_radius(double r) {
    if (r > 0 && std::isfinite(r)) radius_ = r;
    Q_EMIT changed();
}

SelectionRequest SelectionTool::base(int viewport) const {
    SelectionRequest r;
    r.viewport = viewport;
    r.primitive = primitive_;
    r.metaphor = metaphor_;
    r.mode = ctrl_ ? QString("deselect") : mode_;
    r.radius = radius_;
    r.max_angle = max_angle_;
    return r;
}

void SelectionTool::emit_point(int viewport, QPointF p) {
    SelectionRequest r = base(viewport);
    r.point = p;
    last_emit_ = p;
    if (handler_) handler_(r);
}

void SelectionTool::press(int viewport, QPointF p, bool ctrl) {
    if (!active()) return;
    pressed_ = true;
    ctrl_ = ctrl;
    viewport_ = viewport;
    polygon_.assign(1, p);
    cursor_ = p;
    if (!is_lasso()) emit_point(viewport, p);
    Q_EMIT changed();
}

void SelectionTool::move(int viewport, QPointF p) {
    hover(viewport, p);
    if (!pressed_ || viewport != viewport_) return;
    if (is_lasso()) {
        if (QLineF(polygon_.back(), p).length() >= 2.0) polygon_.push_back(p);
    } else if (metaphor_ == "sphere" && QLineF(last_emit_, p).length() >= 4.0) {
        emit_point(viewport, p);  // painting with the sphere
    }
    Q_EMIT changed();
}

void SelectionTool::release(int viewport, QPointF p) {
    if (!pressed_) return;
    pressed_ = false;
    if (is_lasso() && viewport == viewport_) {
        if (QLineF(polygon_.back(), p).length() > 0) polygon_.push_back(p);
        SelectionRequest r = base(viewport_);
        r.polygon = polygon_;
        polygon_.clear();
        if (handler_) handler_(r);  // fewer than 3 points: scene.select says so in the log
    }
    polygon_.clear();
    Q_EMIT changed();
}

void SelectionTool::hover(int viewport, QPointF p) {
    cursor_ = p;
    cursor_viewport_ = viewport;
    if (metaphor_ == "sphere") Q_EMIT changed();
}

void SelectionTool::wheel(double steps) { set_radius(radius_ * std::pow(1.1, steps)); }

void SelectionTool::paint(QPainter& painter, int viewport, double px_per_unit) const {
    if (!active()) return;
    painter.setRenderHint(QPainter::Antialiasing, true);
    if (pressed_ && is_lasso() && viewport == viewport_ && polygon_.size() > 1) {
        QPolygonF poly;
        for (auto& q : polygon_) poly << q;
        painter.setPen(QPen(QColor(255, 140, 0), 1.5, Qt::DashLine));
        painter.setBrush(QColor(255, 140, 0, 40));
        painter.drawPolygon(poly);
    }
    if (metaphor_ == "sphere" && viewport == cursor_viewport_) {
        double r = radius_ * px_per_unit;
        painter.setPen(QPen(QColor(255, 140, 0), 1.5));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(cursor_, r, r);
    }
}

}  // namespace ofapp
