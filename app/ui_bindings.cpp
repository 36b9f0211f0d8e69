// Script-built UI from Python: of.app.window.load_ui / add_toolbox /
// add_action return handles (Panel, PanelWidget, Action) that look their Qt
// objects up in the window's ScriptUi each time, so a handle kept after a
// removal raises instead of touching a deleted widget.
#include <QAbstractButton>
#include <QAction>
#include <QFileInfo>
#include <QWidget>
#include <pybind11/stl.h>

#include "app_bindings.h"
#include "application.h"
#include "main_window.h"
#include "script_ui.h"
#include "ui_form.h"
#include "ui_values.h"

namespace ofapp {

namespace py = pybind11;

namespace {

struct PanelWidget {
    Application* app;
    int panel;
    std::string name;
};
struct ScriptAction {
    Application* app;
    int id;
};

ScriptUi& ui(Application* app) { return app->window().script_ui(); }

const ScriptUi::Entry& entry(Application* app, int id) {
    for (auto& e : ui(app).entries())
        if (e.id == id) return e;
    throw py::value_error("this script UI element was removed");
}

QStringList widget_names(QWidget* root) {
    QStringList out;
    for (QWidget* w : root->findChildren<QWidget*>())
        if (!w->objectName().isEmpty() && !w->objectName().startsWith("qt_")) out << w->objectName();
    return out;
}

}  // namespace

QWidget* find_panel_widget(Application* app, int panel, const std::string& name) {
    QWidget* root = ui(app).content(panel);
    QString n = QString::fromStdString(name);
    if (QWidget* w = root->findChild<QWidget*>(n)) return w;
    for (QAbstractButton* b : root->findChildren<QAbstractButton*>())  // a button also answers to its text
        if (b->text().remove('&') == n) return b;
    throw py::key_error("panel '" + entry(app, panel).title.toStdString() + "' has no widget '" + name + "' (it has: " +
                        widget_names(root).join(", ").toStdString() + ")");
}

namespace {

QWidget* find_widget(Application* app, int panel, const std::string& name) { return find_panel_widget(app, panel, name); }

QString owner() { return QString::fromStdString(py::module_::import("openflipper.app_ui").attr("current_owner")().cast<std::string>()); }

ScriptUi::Kind panel_kind(const std::string& dock, QString& area) {
    if (dock == "toolbox") return ScriptUi::Kind::Toolbox;
    if (dock == "dialog") return ScriptUi::Kind::Dialog;
    area = QString::fromStdString(dock);
    if (area != "left" && area != "right" && area != "top" && area != "bottom")
        throw py::value_error("dock must be 'left', 'right', 'top', 'bottom', 'toolbox' or 'dialog', got '" + dock + "'");
    return ScriptUi::Kind::Dock;
}

PanelHandle add_panel(Application* app, QWidget* content, const QString& title, const std::string& dock) {
    QString area;
    ScriptUi::Kind kind;
    try {
        kind = panel_kind(dock, area);
    } catch (...) {
        delete content;
        throw;
    }
    return PanelHandle{app, ui(app).add_panel(content, title, kind, area, owner())};
}

py::dict describe(const ScriptUi::Entry& e) {
    py::dict d;
    d["id"] = e.id;
    d["kind"] = ScriptUi::kind_name(e.kind);
    d["title"] = e.title.toStdString();
    d["owner"] = e.owner.toStdString();
    return d;
}

}  // namespace

void bind_script_ui(py::module_& m, py::class_<WindowHandle>& window) {
    py::class_<PanelWidget>(m, "PanelWidget", "A named widget of a script panel.")
        .def("clicked", [](PanelWidget& w, py::object fn) {
            connect_clicked(find_widget(w.app, w.panel, w.name), std::move(fn), QString("panel '%1', %2 clicked")
                            .arg(entry(w.app, w.panel).title, QString::fromStdString(w.name)));
            return w;
        }, py::arg("fn"), "Calls fn() when the button is clicked (an exception in fn is logged); returns the widget.")
        .def("changed", [](PanelWidget& w, py::object fn) {
            connect_changed(find_widget(w.app, w.panel, w.name), std::move(fn), QString("panel '%1', %2 changed")
                            .arg(entry(w.app, w.panel).title, QString::fromStdString(w.name)));
            return w;
        }, py::arg("fn"), "Calls fn(value) whenever the value changes; returns the widget.")
        .def_property("value", [](const PanelWidget& w) { return widget_value(find_widget(w.app, w.panel, w.name)); },
                      [](const PanelWidget& w, py::object v) { set_widget_value(find_widget(w.app, w.panel, w.name), v); })
        .def_property("enabled", [](const PanelWidget& w) { return find_widget(w.app, w.panel, w.name)->isEnabled(); },
                      [](const PanelWidget& w, bool on) { find_widget(w.app, w.panel, w.name)->setEnabled(on); })
        .def_property_readonly("type", [](const PanelWidget& w) { return std::string(find_widget(w.app, w.panel, w.name)->metaObject()->className()); },
                               "The Qt class, e.g. 'QSlider'.")
        .def("__repr__", [](const PanelWidget& w) { return "<panel widget '" + w.name + "'>"; });

    py::class_<PanelHandle>(m, "Panel", "A panel scripts added to the window (of.app.window.load_ui / add_toolbox).")
        .def("widget", [](const PanelHandle& p, const std::string& name) {
            find_widget(p.app, p.id, name);
            return PanelWidget{p.app, p.id, name};
        }, py::keep_alive<0, 1>(), "The widget by its object name (a button also by its text); KeyError lists the names.")
        .def("button", [](const PanelHandle& p, const std::string& name) {
            if (!qobject_cast<QAbstractButton*>(find_widget(p.app, p.id, name)))
                throw py::type_error("'" + name + "' in panel '" + entry(p.app, p.id).title.toStdString() + "' is not a button");
            return PanelWidget{p.app, p.id, name};
        }, py::keep_alive<0, 1>(), "The button by its object name or text.")
        .def("value", [](const PanelHandle& p, const std::string& name) { return widget_value(find_widget(p.app, p.id, name)); })
        .def("set_value", [](const PanelHandle& p, const std::string& name, py::object v) { set_widget_value(find_widget(p.app, p.id, name), v); })
        .def_property_readonly("names", [](const PanelHandle& p) {
            std::vector<std::string> out;
            for (auto& n : widget_names(ui(p.app).content(p.id))) out.push_back(n.toStdString());
            return out;
        }, "Object names of its widgets.")
        .def_property_readonly("title", [](const PanelHandle& p) { return entry(p.app, p.id).title.toStdString(); })
        .def_property_readonly("kind", [](const PanelHandle& p) { return std::string(ScriptUi::kind_name(entry(p.app, p.id).kind)); })
        .def_property_readonly("owner", [](const PanelHandle& p) { return entry(p.app, p.id).owner.toStdString(); })
        .def_property_readonly("removed", [](const PanelHandle& p) { return !ui(p.app).exists(p.id); })
        .def("remove", [](const PanelHandle& p) {
            ui(p.app).remove(p.id);
            p.app->process_events(0);
        }, "Removes the panel and its widgets.")
        .def("__repr__", [](const PanelHandle& p) {
            return ui(p.app).exists(p.id) ? "<panel '" + entry(p.app, p.id).title.toStdString() + "'>" : std::string("<removed panel>");
        });

    py::class_<ScriptAction>(m, "Action", "A menu or toolbar action scripts added (of.app.window.add_action).")
        .def("trigger", [](const ScriptAction& a) { qobject_cast<QAction*>(ui(a.app).object(a.id))->trigger(); })
        .def_property_readonly("path", [](const ScriptAction& a) { return entry(a.app, a.id).title.toStdString(); })
        .def_property_readonly("owner", [](const ScriptAction& a) { return entry(a.app, a.id).owner.toStdString(); })
        .def_property_readonly("removed", [](const ScriptAction& a) { return !ui(a.app).exists(a.id); })
        .def("remove", [](const ScriptAction& a) {
            ui(a.app).remove(a.id);
            a.app->process_events(0);
        });

    window
        .def("load_ui", [](const WindowHandle& h, const std::string& path, const std::string& dock, py::object title) {
            QString p = QString::fromStdString(path);
            QWidget* content = load_ui_file(p);
            QString t = !title.is_none() ? QString::fromStdString(py::str(title).cast<std::string>())
                      : !content->windowTitle().isEmpty() ? content->windowTitle() : QFileInfo(p).completeBaseName();
            PanelHandle panel = add_panel(h.app, content, t, dock);
            h.app->process_events(0);
            return panel;
        }, py::arg("path"), py::arg("dock") = "right", py::arg("title") = py::none(), py::keep_alive<0, 1>(),
           "Loads a Qt Designer .ui file as a panel: dock 'left', 'right', 'top', 'bottom', 'toolbox' (a tab beside the "
           "Toolboxes) or 'dialog'. Title: given, the form's windowTitle, or the file name.")
        .def("add_toolbox", [](const WindowHandle& h, const std::string& title, py::sequence widgets, const std::string& dock) {
            QString t = QString::fromStdString(title);
            PanelHandle panel = add_panel(h.app, build_form(widgets, t), t, dock);
            h.app->process_events(0);
            return panel;
        }, py::arg("title"), py::arg("widgets"), py::arg("dock") = "toolbox", py::keep_alive<0, 1>(),
           "A panel of of.ui widgets (Slider, Number, Checkbox, Choice, Text, Label, Button), as a tab beside the Toolboxes "
           "or where dock says (as load_ui).")
        .def("add_action", [](const WindowHandle& h, const std::string& path, py::object fn, const std::string& shortcut, bool toolbar) {
            return ScriptAction{h.app, ui(h.app).add_action(QString::fromStdString(path), QString::fromStdString(shortcut), toolbar,
                                                            std::move(fn), owner())};
        }, py::arg("path"), py::arg("fn"), py::arg("shortcut") = "", py::arg("toolbar") = false, py::keep_alive<0, 1>(),
           "A menu action 'Menu/Submenu/Name' (menus made as needed) that calls fn(); shortcut e.g. 'Ctrl+Shift+S'; "
           "toolbar: also on the Scripts toolbar.")
        .def("script_ui", [](const WindowHandle& h) {
            py::list out;
            for (auto& e : ui(h.app).entries()) out.append(describe(e));
            return out;
        }, "What scripts and plug-ins added: {id, kind, title, owner} each.")
        .def("remove_ui", [](const WindowHandle& h, const std::string& owner) {
            int n = ui(h.app).remove_owner(QString::fromStdString(owner));
            h.app->process_events(0);
            return n;
        }, py::arg("owner") = "", "Removes what one owner added (a plug-in's name; '' scripts); returns how many.");
}

}  // namespace ofapp
