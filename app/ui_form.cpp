#include "ui_form.h"

#include <QCheckBox>
#include <QDir>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QUiLoader>
#include <QVBoxLayout>
#include <cmath>
#include <set>

#include "ui_values.h"

namespace ofapp {

QWidget* load_ui_file(const QString& path) {
    QFile f(path);
    if (!f.open(QFile::ReadOnly)) throw py::value_error("cannot read the UI file '" + path.toStdString() + "': " + f.errorString().toStdString());
    QUiLoader loader;
    loader.setWorkingDirectory(QFileInfo(path).absoluteDir());  // images and includes beside the file
    QWidget* w = loader.load(&f);
    if (!w) throw py::value_error("'" + path.toStdString() + "' is not a Qt Designer .ui file: " + loader.errorString().toStdString());
    return w;
}

namespace {

std::string str_attr(const py::handle& o, const char* name) {
    py::object v = o.attr(name);
    return v.is_none() ? std::string() : py::str(v).cast<std::string>();
}

QWidget* make_input(const py::handle& spec, const std::string& kind, const QString& name, QWidget* parent) {
    if (kind == "slider") {
        auto* s = new QSlider(Qt::Horizontal, parent);
        if (spec.attr("is_float").cast<bool>()) {
            s->setRange(0, spec.attr("steps").cast<int>());
            s->setProperty(kFloatMin, spec.attr("min").cast<double>());
            s->setProperty(kFloatMax, spec.attr("max").cast<double>());
        } else {
            s->setRange(spec.attr("min").cast<int>(), spec.attr("max").cast<int>());
        }
        s->setObjectName(name);
        set_widget_value(s, spec.attr("value"));
        return s;
    }
    if (kind == "number") {
        if (spec.attr("is_float").cast<bool>()) {
            auto* s = new QDoubleSpinBox(parent);
            py::object d = spec.attr("decimals");
            s->setDecimals(d.is_none() ? 4 : d.cast<int>());
            s->setRange(spec.attr("min").cast<double>(), spec.attr("max").cast<double>());
            s->setValue(spec.attr("value").cast<double>());
            return s;
        }
        auto* s = new QSpinBox(parent);
        s->setRange(int(std::max(-2e9, spec.attr("min").cast<double>())), int(std::min(2e9, spec.attr("max").cast<double>())));
        s->setValue(spec.attr("value").cast<int>());
        return s;
    }
    if (kind == "checkbox") {
        auto* c = new QCheckBox(parent);
        c->setChecked(spec.attr("value").cast<bool>());
        return c;
    }
    if (kind == "choice") {
        auto* c = new QComboBox(parent);
        for (auto& o : spec.attr("options")) c->addItem(QString::fromStdString(py::str(o).cast<std::string>()));
        c->setCurrentText(QString::fromStdString(str_attr(spec, "value")));
        return c;
    }
    if (kind == "text") return new QLineEdit(QString::fromStdString(str_attr(spec, "value")), parent);
    throw py::value_error("of.ui: unknown widget kind '" + kind + "'");
}

}  // namespace

QWidget* build_form(const py::sequence& widgets, const QString& title) {
    py::module_ ui = py::module_::import("openflipper.ui");
    py::object base = ui.attr("Widget");
    auto panel = std::make_unique<QWidget>();
    auto* outer = new QVBoxLayout(panel.get());
    auto* form = new QFormLayout;
    outer->addLayout(form);
    outer->addStretch(1);
    std::set<std::string> names;
    for (const py::handle& spec : widgets) {
        if (!py::isinstance(spec, base))
            throw py::type_error("add_toolbox '" + title.toStdString() + "': widgets must be of.ui widgets (Slider, Number, Checkbox, "
                                 "Choice, Text, Label, Button), got " + py::repr(spec).cast<std::string>());
        std::string kind = py::str(spec.attr("kind")).cast<std::string>();
        QString name = QString::fromStdString(str_attr(spec, "name"));
        if (!name.isEmpty() && !names.insert(name.toStdString()).second)
            throw py::value_error("add_toolbox '" + title.toStdString() + "': two widgets are named '" + name.toStdString() + "'");
        QString what = QString("panel '%1', %2").arg(title, name);
        if (kind == "label") {
            auto* l = new QLabel(QString::fromStdString(str_attr(spec, "text")), panel.get());
            l->setObjectName(name);
            form->addRow(l);
        } else if (kind == "button") {
            auto* b = new QPushButton(QString::fromStdString(str_attr(spec, "text")), panel.get());
            b->setObjectName(name);
            if (!spec.attr("on_click").is_none()) connect_clicked(b, spec.attr("on_click"), what + " clicked");
            form->addRow(b);
        } else {
            QWidget* w = make_input(spec, kind, name, panel.get());
            w->setObjectName(name);
            std::string label = str_attr(spec, "label");
            form->addRow(QString::fromStdString(label.empty() ? name.toStdString() : label), w);
            if (!spec.attr("on_change").is_none()) connect_changed(w, spec.attr("on_change"), what + " changed");
        }
    }
    return panel.release();
}

}  // namespace ofapp
