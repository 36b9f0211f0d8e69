#include "ui_values.h"

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSpinBox>
#include <QTextEdit>
#include <cmath>

#include "py_callback.h"

namespace ofapp {

namespace {

QString describe(QWidget* w) { return QString("%1 '%2'").arg(w->metaObject()->className(), w->objectName()); }

bool is_float_slider(QWidget* w) { return w->property(kFloatMin).isValid() && w->property(kFloatMax).isValid(); }

double slider_to_float(QAbstractSlider* s) {
    double lo = s->property(kFloatMin).toDouble(), hi = s->property(kFloatMax).toDouble();
    int span = s->maximum() - s->minimum();
    return span > 0 ? lo + (hi - lo) * double(s->value() - s->minimum()) / span : lo;
}

int float_to_slider(QAbstractSlider* s, double v) {
    double lo = s->property(kFloatMin).toDouble(), hi = s->property(kFloatMax).toDouble();
    if (!(v >= std::min(lo, hi) && v <= std::max(lo, hi)))
        throw py::value_error(describe(s).toStdString() + ": " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "]");
    return s->minimum() + int(std::lround((v - lo) / (hi - lo) * (s->maximum() - s->minimum())));
}

template <class Int>
void set_in_range(Int* w, int v) {
    if (v < w->minimum() || v > w->maximum())
        throw py::value_error(describe(w).toStdString() + ": " + std::to_string(v) + " is outside [" + std::to_string(w->minimum()) + ", " +
                              std::to_string(w->maximum()) + "]");
    w->setValue(v);
}

}  // namespace

py::object widget_value(QWidget* w) {
    if (auto* s = qobject_cast<QAbstractSlider*>(w)) return is_float_slider(w) ? py::object(py::float_(slider_to_float(s))) : py::int_(s->value());
    if (auto* s = qobject_cast<QSpinBox*>(w)) return py::int_(s->value());
    if (auto* s = qobject_cast<QDoubleSpinBox*>(w)) return py::float_(s->value());
    if (auto* b = qobject_cast<QAbstractButton*>(w)) {
        if (b->isCheckable()) return py::bool_(b->isChecked());
        throw py::type_error(describe(w).toStdString() + " is a push button: it has no value (connect to clicked)");
    }
    if (auto* e = qobject_cast<QLineEdit*>(w)) return py::str(e->text().toStdString());
    if (auto* e = qobject_cast<QPlainTextEdit*>(w)) return py::str(e->toPlainText().toStdString());
    if (auto* e = qobject_cast<QTextEdit*>(w)) return py::str(e->toPlainText().toStdString());
    if (auto* c = qobject_cast<QComboBox*>(w)) return py::str(c->currentText().toStdString());
    if (auto* l = qobject_cast<QLabel*>(w)) return py::str(l->text().toStdString());
    throw py::type_error(describe(w).toStdString() + " has no value (sliders, spin boxes, check boxes, line and text edits, "
                         "combo boxes and labels have one)");
}

void set_widget_value(QWidget* w, const py::object& v) {
    try {
        if (auto* s = qobject_cast<QAbstractSlider*>(w)) {
            int i = is_float_slider(w) ? float_to_slider(s, v.cast<double>()) : v.cast<int>();
            return set_in_range(s, i);
        }
        if (auto* s = qobject_cast<QSpinBox*>(w)) return set_in_range(s, v.cast<int>());
        if (auto* s = qobject_cast<QDoubleSpinBox*>(w)) return s->setValue(v.cast<double>());
        if (auto* b = qobject_cast<QAbstractButton*>(w); b && b->isCheckable()) return b->setChecked(v.cast<bool>());
        if (auto* e = qobject_cast<QLineEdit*>(w)) return e->setText(QString::fromStdString(v.cast<std::string>()));
        if (auto* e = qobject_cast<QPlainTextEdit*>(w)) return e->setPlainText(QString::fromStdString(v.cast<std::string>()));
        if (auto* e = qobject_cast<QTextEdit*>(w)) return e->setPlainText(QString::fromStdString(v.cast<std::string>()));
        if (auto* l = qobject_cast<QLabel*>(w)) return l->setText(QString::fromStdString(v.cast<std::string>()));
        if (auto* c = qobject_cast<QComboBox*>(w)) {
            QString t = QString::fromStdString(v.cast<std::string>());
            int i = c->findText(t);
            if (i < 0) {
                QStringList items;
                for (int k = 0; k < c->count(); ++k) items << c->itemText(k);
                throw py::value_error(describe(w).toStdString() + ": '" + t.toStdString() + "' is not one of " + items.join(", ").toStdString());
            }
            return c->setCurrentIndex(i);
        }
    } catch (const py::cast_error&) {
        throw py::type_error(describe(w).toStdString() + ": cannot set it to " + py::repr(v).cast<std::string>());
    }
    throw py::type_error(describe(w).toStdString() + " has no value to set");
}

void connect_clicked(QWidget* w, py::object fn, const QString& what) {
    auto* b = qobject_cast<QAbstractButton*>(w);
    if (!b) throw py::type_error(describe(w).toStdString() + " is not a button: it has no clicked signal");
    auto* cb = new PyCallback(std::move(fn), what, b);
    QObject::connect(b, &QAbstractButton::clicked, cb, [cb] { cb->call(); });
}

void connect_changed(QWidget* w, py::object fn, const QString& what) {
    auto* cb = new PyCallback(std::move(fn), what, w);
    auto value = [w] { return widget_value(w); };
    auto fire = [cb, value] { cb->call(value); };
    if (auto* slider = qobject_cast<QAbstractSlider*>(w)) QObject::connect(slider, &QAbstractSlider::valueChanged, cb, fire);
    else if (auto* spin = qobject_cast<QSpinBox*>(w)) QObject::connect(spin, &QSpinBox::valueChanged, cb, fire);
    else if (auto* dspin = qobject_cast<QDoubleSpinBox*>(w)) QObject::connect(dspin, &QDoubleSpinBox::valueChanged, cb, fire);
    else if (auto* button = qobject_cast<QAbstractButton*>(w); button && button->isCheckable())
        QObject::connect(button, &QAbstractButton::toggled, cb, fire);
    else if (auto* line = qobject_cast<QLineEdit*>(w)) QObject::connect(line, &QLineEdit::textChanged, cb, fire);
    else if (auto* plain = qobject_cast<QPlainTextEdit*>(w)) QObject::connect(plain, &QPlainTextEdit::textChanged, cb, fire);
    else if (auto* text = qobject_cast<QTextEdit*>(w)) QObject::connect(text, &QTextEdit::textChanged, cb, fire);
    else if (auto* combo = qobject_cast<QComboBox*>(w)) QObject::connect(combo, &QComboBox::currentIndexChanged, cb, fire);
    else {
        delete cb;
        throw py::type_error(describe(w).toStdString() + " has no value that changes");
    }
}

}  // namespace ofapp
