// of.app.test: input as a user gives it, through QTest events on the real
// widgets (mouse on the viewports, keys in the console, clicks on toolbox
// buttons), so tests exercise the same paths as people.
#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QSlider>
#include <QSpinBox>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QMouseEvent>
#include <QUrl>
#include <QPushButton>
#include <QToolBar>
#include <QSplitter>
#include <QLabel>
#include <QLineEdit>
#include <QTest>
#include <pybind11/stl.h>

#include "app_bindings.h"
#include "application.h"
#include "job_tracker.h"
#include "main_window.h"
#include "network_panel.h"
#include "object_list.h"
#include "openflipper/core/errors.h"
#include "param_widget.h"
#include "python_console.h"
#include "toolbox.h"
#include "viewport_widget.h"

namespace ofapp {

namespace py = pybind11;

namespace {

Qt::KeyboardModifiers modifiers(const std::string& s) {
    Qt::KeyboardModifiers m;
    if (s.find("ctrl") != std::string::npos) m |= Qt::ControlModifier;
    if (s.find("shift") != std::string::npos) m |= Qt::ShiftModifier;
    if (s.find("alt") != std::string::npos) m |= Qt::AltModifier;
    return m;
}

Qt::MouseButton button(const std::string& b) {
    if (b == "left") return Qt::LeftButton;
    if (b == "middle") return Qt::MiddleButton;
    if (b == "right") return Qt::RightButton;
    throw of::InvalidInput("button must be left, middle or right, got '" + b + "'");
}

// Viewport pixel -> widget point (the widget's logical coordinates).
QPoint to_widget(ViewportWidget& w, size_t view, double x, double y) {
    if (view >= w.count()) throw of::IndexOutOfRange("view " + std::to_string(view) + " of " + std::to_string(w.count()));
    QRectF r = w.viewport_rect(view);
    double dpr = w.devicePixelRatioF();
    return QPoint(int(std::lround(r.x() + x / dpr)), int(std::lround(r.y() + y / dpr)));
}

NetworkPanel& network_panel(Application& app) {
    auto* p = app.window().findChild<NetworkPanel*>();
    if (!p) throw std::runtime_error("the window has no Network panel");
    return *p;
}

void click_button(QWidget& w, const QString& text) {
    for (QPushButton* b : w.findChildren<QPushButton*>())
        if (b->text() == text) return b->click();
    throw of::InvalidInput("no button '" + text.toStdString() + "'");
}

void drag(Application& app, size_t view, const std::vector<std::pair<double, double>>& pts, Qt::MouseButton b, Qt::KeyboardModifiers m) {
    if (pts.empty()) throw of::InvalidInput("a drag needs at least one point");
    ViewportWidget& w = app.window().viewports();
    QTest::mousePress(&w, b, m, to_widget(w, view, pts[0].first, pts[0].second));
    for (size_t i = 1; i < pts.size(); ++i) QTest::mouseMove(&w, to_widget(w, view, pts[i].first, pts[i].second));
    QTest::mouseRelease(&w, b, m, to_widget(w, view, pts.back().first, pts.back().second));
    app.process_events(0);
}

FunctionForm* form_of(Application& app, const std::string& plugin, const std::string& fn) {
    FunctionForm* form = app.window().toolboxes().form(plugin, fn);
    if (!form) throw py::value_error("no toolbox form for " + plugin + "." + fn);
    return form;
}

FunctionForm* start_form(Application& app, const std::string& plugin, const std::string& fn, const std::map<std::string, std::string>& values) {
    FunctionForm* form = form_of(app, plugin, fn);
    app.window().toolboxes().show_form(form);
    for (auto& [k, v] : values) {
        ParamWidget* p = form->param(k);
        if (!p) throw py::value_error(plugin + "." + fn + " has no parameter '" + k + "'");
        p->set_text(QString::fromStdString(v));
    }
    QTest::mouseClick(form->run_button(), Qt::LeftButton);
    return form;
}

py::dict status(const FunctionForm& form) {
    py::dict d;
    d["busy"] = form.busy();
    d["progress"] = form.progress();
    d["state"] = form.busy() ? std::string("running") : form.last_state().toStdString();
    d["message"] = form.last_message().toStdString();
    return d;
}

QString plain(QString title) {
    title.remove('&');
    int paren = int(title.indexOf(" ("));
    return (paren > 0 ? title.left(paren) : title).trimmed();
}

QAction* find_menu_action(MainWindow& w, const QString& path) {
    QStringList parts = path.split('/');
    QList<QAction*> actions = w.menuBar()->actions();
    for (int i = 0; i < parts.size(); ++i) {
        QAction* found = nullptr;
        for (QAction* a : actions)
            if (plain(a->text()) == parts[i]) found = a;
        if (!found) throw py::value_error("no menu entry '" + parts[i].toStdString() + "' in '" + path.toStdString() + "'");
        if (i + 1 == parts.size()) return found;
        QMenu* menu = found->menu();
        if (!menu) throw py::value_error("'" + parts[i].toStdString() + "' is not a menu");
        Q_EMIT menu->aboutToShow();  // menus fill themselves when they open
        actions = menu->actions();
    }
    throw py::value_error("empty menu path");
}

void trigger_menu(MainWindow& w, const QString& path) { find_menu_action(w, path)->trigger(); }

}  // namespace

void bind_test_hooks(py::module_& m) {
    py::class_<TestHooks>(m, "TestHooks", "QTest-driven input for tests (of.app.test).")
        .def("drag", [](const TestHooks& t, size_t view, const std::vector<std::pair<double, double>>& pts, const std::string& b,
                        const std::string& mods) { drag(*t.app, view, pts, button(b), modifiers(mods)); },
             py::arg("view"), py::arg("points"), py::arg("button") = "left", py::arg("modifiers") = "",
             "Press at points[0], move through the others, release at the last (viewport pixels).")
        .def("lasso", [](const TestHooks& t, size_t view, const std::vector<std::pair<double, double>>& pts, const std::string& mods) {
            if (pts.size() < 3) throw py::value_error("a lasso needs at least 3 points");
            drag(*t.app, view, pts, Qt::LeftButton, modifiers(mods));
        }, py::arg("view"), py::arg("points"), py::arg("modifiers") = "",
           "Draws a lasso with the left button through points (viewport pixels); the toolbar's lasso tool must be chosen.")
        .def("click", [](const TestHooks& t, size_t view, double x, double y, const std::string& b, const std::string& mods) {
            ViewportWidget& w = t.app->window().viewports();
            QTest::mouseClick(&w, button(b), modifiers(mods), to_widget(w, view, x, y));
            t.app->process_events(0);
        }, py::arg("view"), py::arg("x"), py::arg("y"), py::arg("button") = "left", py::arg("modifiers") = "")
        .def("hover", [](const TestHooks& t, size_t view, double x, double y) {
            ViewportWidget& w = t.app->window().viewports();
            QPoint p = to_widget(w, view, x, y);
            QMouseEvent e(QEvent::MouseMove, QPointF(p), QPointF(w.mapToGlobal(p)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
            QApplication::sendEvent(&w, &e);
            t.app->process_events(0);
        }, py::arg("view"), py::arg("x"), py::arg("y"), "The mouse moved over viewport pixel (x, y), no button pressed.")
        .def("wheel", [](const TestHooks& t, size_t view, double x, double y, double steps) {
            ViewportWidget& w = t.app->window().viewports();
            QPoint p = to_widget(w, view, x, y);
            QWheelEvent e(QPointF(p), QPointF(w.mapToGlobal(p)), QPoint(), QPoint(0, int(std::lround(steps * 120))), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(&w, &e);
            t.app->process_events(0);
        }, py::arg("view"), py::arg("x"), py::arg("y"), py::arg("steps") = 1.0, "Mouse wheel steps (positive: away from the user).")
        .def("key", [](const TestHooks& t, const std::string& key, const std::string& mods) {
            ViewportWidget& w = t.app->window().viewports();
            w.setFocus();
            QKeySequence seq(QString::fromStdString(key));
            if (seq.isEmpty()) throw py::value_error("unknown key '" + key + "'");
            QTest::keyClick(&w, Qt::Key(seq[0].key()), modifiers(mods) | seq[0].keyboardModifiers());
            t.app->process_events(0);
        }, py::arg("key"), py::arg("modifiers") = "", "A key press in the viewports ('A', 'Left', '+', ...).")
        .def("console_type", [](const TestHooks& t, const std::string& text) {
            ConsoleInput* in = t.app->window().console().input();
            in->setFocus();
            for (const QString& line : QString::fromStdString(text).split('\n')) {
                QTest::keyClicks(in, line);
                QTest::keyClick(in, Qt::Key_Return);
            }
            t.app->process_events(0);
        }, "Types text into the console (each line followed by Return).")
        .def("console_key", [](const TestHooks& t, const std::string& key) {
            ConsoleInput* in = t.app->window().console().input();
            in->setFocus();
            QKeySequence seq(QString::fromStdString(key));
            if (seq.isEmpty()) throw py::value_error("unknown key '" + key + "'");
            QTest::keyClick(in, Qt::Key(seq[0].key()), seq[0].keyboardModifiers());
            return in->text().toStdString();
        }, "A key in the console input (e.g. 'Up' for history); returns the input line.")
        .def("console_complete", [](const TestHooks& t, const std::string& text) {
            ConsoleInput* in = t.app->window().console().input();
            in->setFocus();
            in->clear();
            QTest::keyClicks(in, QString::fromStdString(text));
            QTest::keyClick(in, Qt::Key_Tab);
            std::string out = in->text().toStdString();
            in->clear();
            return out;
        }, "Types text and Tab into the console input; returns the completed input line.")
        .def("start_toolbox", [](const TestHooks& t, const std::string& plugin, const std::string& fn,
                                 const std::map<std::string, std::string>& values) { start_form(*t.app, plugin, fn, values); },
             py::arg("plugin"), py::arg("function"), py::arg("values") = std::map<std::string, std::string>{},
             "Fills a toolbox form (values as typed text) and clicks Run; returns at once.")
        .def("toolbox_form", [](const TestHooks& t, const std::string& plugin, const std::string& fn) {
            py::list out;
            for (ParamWidget* p : form_of(*t.app, plugin, fn)->params()) {
                py::dict d;
                QWidget* in = p->input();
                d["name"] = p->spec().name;
                d["widget"] = std::string(in->metaObject()->className());
                d["text"] = p->text().toStdString();
                d["given"] = !p->optional_unset();
                if (auto* sb = qobject_cast<QSpinBox*>(in)) d["range"] = py::make_tuple(sb->minimum(), sb->maximum());
                if (auto* ds = qobject_cast<QDoubleSpinBox*>(in)) d["range"] = py::make_tuple(ds->minimum(), ds->maximum());
                if (auto* co = qobject_cast<QComboBox*>(in)) {
                    std::vector<std::string> items;
                    for (int i = 0; i < co->count(); ++i) items.push_back(co->itemText(i).toStdString());
                    d["choices"] = items;
                }
                out.append(d);
            }
            return out;
        }, "The generated widgets of a form: name, widget class, text, given, range, choices.")
        .def("toolbox_status", [](const TestHooks& t, const std::string& plugin, const std::string& fn) {
            return status(*form_of(*t.app, plugin, fn));
        }, "busy, progress (the bar, 0..1), state and message of the last run.")
        .def("run_toolbox", [](const TestHooks& t, const std::string& plugin, const std::string& fn, const std::map<std::string, std::string>& values,
                               double timeout) {
            FunctionForm* form = start_form(*t.app, plugin, fn, values);
            QElapsedTimer timer;
            timer.start();
            while (form->busy() && timer.elapsed() < timeout * 1000) t.app->process_events(0.005);
            return status(*form);
        }, py::arg("plugin"), py::arg("function"), py::arg("values") = std::map<std::string, std::string>{}, py::arg("timeout") = 60.0,
           "start_toolbox, then runs the event loop until the job ends (or timeout); returns toolbox_status.")
        .def("cancel_toolbox", [](const TestHooks& t, const std::string& plugin, const std::string& fn) {
            QTest::mouseClick(form_of(*t.app, plugin, fn)->cancel_button(), Qt::LeftButton);
        }, "Clicks the form's Cancel button.")
        .def("network_start", [](const TestHooks& t, const std::string& serve, const std::string& connect, const std::string& keys,
                                 const std::string& role) {
            NetworkPanel& p = network_panel(*t.app);
            p.findChild<QLineEdit*>("net_serve")->setText(QString::fromStdString(serve));
            p.findChild<QLineEdit*>("net_connect")->setText(QString::fromStdString(connect));
            p.findChild<QLineEdit*>("net_keys")->setText(QString::fromStdString(keys));
            p.findChild<QComboBox*>("net_role")->setCurrentText(QString::fromStdString(role));
            click_button(p, "Start");
            t.app->process_events(0);
        }, py::arg("serve"), py::arg("connect") = "", py::arg("keys") = "~/.openflipper/keys", py::arg("role") = "both",
           "Fills the Network panel's fields and clicks Start.")
        .def("network_stop", [](const TestHooks& t) { click_button(network_panel(*t.app), "Stop"); })
        .def("network_panel", [](const TestHooks& t) {
            NetworkPanel& p = network_panel(*t.app);
            p.refresh();
            py::dict d;
            d["peers"] = p.peer_table();
            d["status"] = p.findChild<QLabel*>("net_status")->text().toStdString();
            d["role"] = p.findChild<QComboBox*>("net_role")->currentText().toStdString();
            return d;
        }, "What the Network panel shows: its peers table, status line and role.")
        .def("toolbar_click", [](const TestHooks& t, const std::string& toolbar, const std::string& action) {
            auto* bar = t.app->window().findChild<QToolBar*>(QString::fromStdString(toolbar));
            if (!bar || bar->isHidden()) throw py::value_error("no toolbar '" + toolbar + "' is shown");
            for (QAction* a : bar->actions())
                if (a->text().remove('&') == QString::fromStdString(action)) {
                    QWidget* button = bar->widgetForAction(a);
                    QTest::mouseClick(button, Qt::LeftButton, Qt::NoModifier, button->rect().center());
                    t.app->process_events(0);
                    return;
                }
            throw py::value_error("toolbar '" + toolbar + "' has no action '" + action + "'");
        }, py::arg("toolbar"), py::arg("action"), "Clicks a toolbar's button with the mouse (by the toolbar's object name).")
        .def("shortcut", [](const TestHooks& t, const std::string& keys) {
            MainWindow& w = t.app->window();
            QKeySequence seq(QString::fromStdString(keys));
            if (seq.isEmpty()) throw py::value_error("unknown key sequence '" + keys + "'");
            w.activateWindow();
            if (!QTest::qWaitForWindowActive(&w, 5000)) throw std::runtime_error("the window did not become active: no shortcut reaches it");
            QTest::keySequence(&w, seq);
            t.app->process_events(0);
        }, py::arg("keys"), "Presses a key sequence in the active window, e.g. 'Ctrl+Z' (menu shortcuts).")
        .def("drag_divider", [](const TestHooks& t, size_t k, int delta) {
            QSplitter* s = t.app->window().viewports().splitter(k);
            if (!s) throw py::value_error("no divider " + std::to_string(k) + " in the " +
                                          of::layout_name(t.app->window().viewports().view().layout()) + " layout");
            QSplitterHandle* h = s->handle(1);
            QPoint from = h->rect().center(), to = from + (s->orientation() == Qt::Horizontal ? QPoint(delta, 0) : QPoint(0, delta));
            // QSplitterHandle follows the global position of a move with the left button held; the handle moves
            // under the mouse, so the points are placed on the screen once, where it starts.
            QPoint screen_origin = h->mapToGlobal(QPoint(0, 0));
            auto send = [h, screen_origin](QEvent::Type type, QPoint at, Qt::MouseButton b, Qt::MouseButtons held) {
                QPoint global = screen_origin + at;
                QMouseEvent e(type, QPointF(h->mapFromGlobal(global)), QPointF(global), b, held, Qt::NoModifier);
                QApplication::sendEvent(h, &e);
            };
            send(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
            for (int step = 1; step <= 4; ++step) send(QEvent::MouseMove, from + (to - from) * step / 4, Qt::NoButton, Qt::LeftButton);
            send(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
            t.app->process_events(0);
        }, py::arg("divider"), py::arg("delta"),
           "Drags divider k (0: the outer one; quad: 1 top row, 2 bottom row) by delta logical pixels with the mouse.")
        .def("ui_click", [](const TestHooks& t, const PanelHandle& panel, const std::string& name) {
            QWidget* w = find_panel_widget(t.app, panel.id, name);
            if (!w->isVisible()) throw std::runtime_error("'" + name + "' is not shown: a user could not click it");
            QTest::mouseClick(w, Qt::LeftButton, Qt::NoModifier, w->rect().center());
            t.app->process_events(0);
        }, py::arg("panel"), py::arg("name"), "Clicks a script panel's widget (by name or a button's text) with the mouse.")
        .def("ui_key", [](const TestHooks& t, const PanelHandle& panel, const std::string& name, const std::string& key, int times) {
            QWidget* w = find_panel_widget(t.app, panel.id, name);
            QKeySequence seq(QString::fromStdString(key));
            if (seq.isEmpty()) throw py::value_error("unknown key '" + key + "'");
            w->setFocus();
            for (int i = 0; i < times; ++i) QTest::keyClick(w, Qt::Key(seq[0].key()), seq[0].keyboardModifiers());
            t.app->process_events(0);
        }, py::arg("panel"), py::arg("name"), py::arg("key"), py::arg("times") = 1,
           "Key presses in a script panel's widget ('Right' moves a slider a step, 'PgUp' a page).")
        .def("menu", [](const TestHooks& t, const std::string& path) {
            trigger_menu(t.app->window(), QString::fromStdString(path));
            t.app->process_events(0);
        }, "Triggers a menu action by its path, e.g. 'View/Draw modes/wireframe' (menu titles without their suffix).")
        .def("menu_entry", [](const TestHooks& t, const std::string& path) {
            QAction* a = find_menu_action(t.app->window(), QString::fromStdString(path));
            py::dict d;
            d["text"] = a->text().toStdString();
            d["enabled"] = a->isEnabled();
            d["checked"] = a->isChecked();
            d["tooltip"] = a->toolTip().toStdString();
            return d;
        }, "A menu action's text, enabled and checked state and tooltip, by its path as for menu().")
        .def("drop_files", [](const TestHooks& t, std::vector<std::string> paths) {
            MainWindow& w = t.app->window();
            auto* mime = new QMimeData;
            QList<QUrl> urls;
            for (auto& p : paths) urls << QUrl::fromLocalFile(QString::fromStdString(p));
            mime->setUrls(urls);
            QPoint at = w.rect().center();
            QDragEnterEvent enter(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(&w, &enter);
            if (!enter.isAccepted()) throw std::runtime_error("the window refused the drag");
            QDropEvent drop(QPointF(at), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(&w, &drop);
            delete mime;
            t.app->process_events(0);
        }, "Drags files onto the window and drops them (as from a file manager).")
        .def("select_objects", [](const TestHooks& t, std::vector<int> ids) {
            ObjectList& l = t.app->window().objects();
            l.refresh(true);
            l.clearSelection();
            for (int id : ids)
                if (auto* item = l.item_of(id)) item->setSelected(true);
        }, "Selects rows of the object list (by object id).")
        .def("object_list_action", [](const TestHooks& t, const std::string& action, const std::string& arg) {
            ObjectList& l = t.app->window().objects();
            if (action == "delete") l.remove_selected();
            else if (action == "group") l.group_selected(QString::fromStdString(arg.empty() ? "group" : arg));
            else if (action == "ungroup") l.ungroup_selected();
            else throw py::value_error("action must be delete, group or ungroup");
            t.app->process_events(0);
        }, py::arg("action"), py::arg("arg") = "")
        .def("object_list_check", [](const TestHooks& t, int id, const std::string& column, bool on) {
            ObjectList& l = t.app->window().objects();
            QTreeWidgetItem* item = l.item_of(id);
            if (!item) throw py::value_error("object " + std::to_string(id) + " is not in the list");
            int col = column == "visible" ? ObjectList::kVisible : column == "target" ? ObjectList::kTarget : column == "source" ? ObjectList::kSource : -1;
            if (col < 0) throw py::value_error("column must be visible, target or source");
            item->setCheckState(col, on ? Qt::Checked : Qt::Unchecked);  // as a click on the box does
            t.app->process_events(0);
        })
        .def("object_list_opacity", [](const TestHooks& t, int id, int percent) {
            ObjectList& l = t.app->window().objects();
            l.refresh();
            QSlider* s = l.opacity_slider(id);
            if (!s) throw py::value_error("object " + std::to_string(id) + " has no opacity slider in the list (a group, or not listed)");
            if (percent < s->minimum() || percent > s->maximum()) throw py::value_error("percent must lie in 0..100, got " + std::to_string(percent));
            s->setSliderDown(true);  // as a drag of the handle: pressed, moved, let go
            s->setSliderPosition(percent);
            s->setSliderDown(false);
            t.app->process_events(0);
        }, py::arg("id"), py::arg("percent"), "Drags object id's opacity slider in the object list to percent and lets it go.")
        .def("object_list_opacity_shown", [](const TestHooks& t, int id) {
            QSlider* s = t.app->window().objects().opacity_slider(id);
            if (!s) throw py::value_error("object " + std::to_string(id) + " has no opacity slider in the list");
            return s->value();
        }, py::arg("id"), "The percent object id's opacity slider shows.")
        .def("object_list_rename", [](const TestHooks& t, int id, const std::string& name) {
            ObjectList& l = t.app->window().objects();
            QTreeWidgetItem* item = l.item_of(id);
            if (!item) throw py::value_error("object " + std::to_string(id) + " is not in the list");
            item->setText(ObjectList::kName, QString::fromStdString(name));  // as inline editing commits
            t.app->process_events(0);
        });
}

}  // namespace ofapp
