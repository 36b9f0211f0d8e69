// of.app.window: the main window from Python (snapshots, layout, files,
// log, console, editor, toolboxes, selection tools, timeline).
#include <QAction>
#include <QDialog>
#include <QDockWidget>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "app_bindings.h"
#include "application.h"
#include "edit_history.h"
#include "log_widget.h"
#include "main_window.h"
#include "object_list.h"
#include "python_console.h"
#include "script_editor.h"
#include "selection_tool.h"
#include "selection_toolbar.h"
#include "snapshot.h"
#include "toolbox.h"
#include "viewport_widget.h"

namespace ofapp {

namespace py = pybind11;

namespace {

MainWindow& win(const WindowHandle& h) { return h.app->window(); }

py::array to_numpy(const of::Image& img) {
    py::array_t<uint8_t> a({img.height, img.width, 4});
    std::copy(img.pixels.begin(), img.pixels.end(), a.mutable_data());
    return a;
}

}  // namespace

void bind_window(py::module_& m) {
    py::class_<WindowHandle> window(m, "Window", "The app's main window (of.app.window).");
    bind_script_ui(m, window);
    window
        .def("snapshot", [](const WindowHandle& h, py::object path, bool from_screen) {
            h.app->process_events(0);
            of::Image img = grab_widget(win(h), from_screen);
            if (!path.is_none()) write_png(QString::fromStdString(py::str(path)), img);
            return to_numpy(img);
        }, py::arg("path") = py::none(), py::arg("from_screen") = false,
           "The whole window as (H, W, 4) uint8; also written as PNG when path is given. from_screen: as the "
           "window system displays it (read back from the screen) instead of painted again by the widgets.")
        .def("snapshot_view", [](const WindowHandle& h, size_t i, py::object path) {
            of::Image img = grab_viewport(win(h).viewports(), i);
            if (!path.is_none()) write_png(QString::fromStdString(py::str(path)), img);
            return to_numpy(img);
        }, py::arg("view") = 0, py::arg("path") = py::none(), "Viewport i as rendered, (H, W, 4) uint8; PNG when path is given.")
        .def("snapshot_large", [](const WindowHandle& h, int width, int height, int tile_size, py::object path) {
            if (tile_size < 0) throw py::value_error("tile_size must be >= 0 (0: the GL limit), got " + std::to_string(tile_size));
            of::Image img = grab_view_tiled(win(h).viewports(), width, height, tile_size);
            if (!path.is_none()) write_png(QString::fromStdString(py::str(path)), img);
            return to_numpy(img);
        }, py::arg("width"), py::arg("height"), py::arg("tile_size") = 0, py::arg("path") = py::none(),
           "File > Save high-resolution snapshot: the view as a width x height image of any size, put together from "
           "tiles of at most tile_size pixels a side (0: the GL limit), (H, W, 4) uint8; PNG when path is given. "
           "The same as of.app.view.snapshot(width, height, tile_size=...).")
        .def_property_readonly("frames_rendered", [](const WindowHandle& h) { return win(h).viewports().frames_rendered(); },
                               "Frames the viewports rendered since the window opened (repaints follow events; an idle window renders none).")
        .def_property("pointer", [](const WindowHandle& h) { return win(h).viewports().pointer_follows(); },
                      [](const WindowHandle& h, bool on) { win(h).viewports().set_pointer_follows(on); },
                      "View > 3D pointer follows the mouse: the pointer sits on the surface under the cursor (View.pointer_at).")
        .def_property("layout", [](const WindowHandle& h) { return std::string(of::layout_name(win(h).viewports().view().layout())); },
                      [](const WindowHandle& h, const std::string& l) { win(h).set_layout(of::parse_layout(l)); },
                      "'single', 'horizontal', 'vertical' or 'quad'.")
        .def_property("split_sizes", [](const WindowHandle& h) { return win(h).viewports().split_sizes(); },
                      [](const WindowHandle& h, const std::vector<std::vector<int>>& s) {
                          win(h).viewports().set_split_sizes(s);
                          h.app->process_events(0);
                      },
                      "Pane sizes of each divider (logical pixels), the outer one first: [[a, b]] for two viewports, "
                      "[[top, bottom], [left, right], [left, right]] for four.")
        .def_property("maximized", [](const WindowHandle& h) { return win(h).viewports().maximized(); },
                      [](const WindowHandle& h, int i) {
                          win(h).viewports().set_maximized(i);
                          h.app->process_events(0);
                      }, "The viewport shown over the whole area, -1 for none.")
        .def_property("active_view", [](const WindowHandle& h) { return win(h).viewports().active(); },
                      [](const WindowHandle& h, int i) { win(h).viewports().set_active(i); }, "The viewport the View menu acts on.")
        .def("resize", [](const WindowHandle& h, int w, int hh) {
            if (w <= 0 || hh <= 0) throw py::value_error("window size must be positive");
            win(h).resize(w, hh);
            h.app->process_events(0.05);
        })
        .def_property_readonly("size", [](const WindowHandle& h) { return py::make_tuple(win(h).width(), win(h).height()); })
        .def_property("view_size", [](const WindowHandle& h) {
            auto& v = win(h).viewports().view();
            return py::make_tuple(v.width(), v.height());
        }, [](const WindowHandle& h, py::object size) {
            ViewportWidget& v = win(h).viewports();
            if (size.is_none()) {
                v.setMinimumSize(160, 120);
                v.setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
            } else {
                auto wh = size.cast<std::pair<int, int>>();
                if (wh.first < 16 || wh.second < 16) throw py::value_error("view_size must be at least 16x16");
                v.setFixedSize(wh.first, wh.second);
                win(h).adjustSize();
            }
            h.app->process_events(0.05);
        }, "Size of the 3D area (all viewports) in device pixels; set (w, h) to fix it (reproducible images), None to release.")
        .def_property_readonly("view_origin", [](const WindowHandle& h) {
            QPoint p = win(h).viewports().mapTo(&win(h), QPoint(0, 0));
            return py::make_tuple(p.x(), p.y());
        }, "Top-left corner of the 3D area in the window's snapshot.")
        .def("load", [](const WindowHandle& h, std::vector<std::string> paths) {
            QStringList l;
            for (auto& p : paths) l << QString::fromStdString(p);
            return win(h).load(l);
        }, "Loads files as File > Open does (logged; added to the recent files); returns how many loaded.")
        .def("save", [](const WindowHandle& h, py::object obj, const std::string& path) {
            return win(h).save(obj.attr("id").cast<int>(), QString::fromStdString(path));
        }, py::arg("obj"), py::arg("path"))
        .def_property_readonly("recent_files", [](const WindowHandle& h) {
            std::vector<std::string> out;
            for (auto& p : win(h).recent_files()) out.push_back(p.toStdString());
            return out;
        })
        .def("log_records", [](const WindowHandle& h, int min_level) {
            py::list out;
            for (auto& e : win(h).log().entries())
                if (e.level >= min_level) out.append(py::make_tuple(e.level, e.source.toStdString(), e.message.toStdString()));
            return out;
        }, py::arg("min_level") = 0, "(level, source, message) shown in the log widget; level 25 marks script commands.")
        .def("log_shown", [](const WindowHandle& h, int min_level, const std::string& text) {
            win(h).log().set_min_level(min_level);
            win(h).log().set_filter_text(QString::fromStdString(text));
            std::vector<std::string> out;
            for (auto& l : win(h).log().shown()) out.push_back(l.toStdString());
            return out;
        }, py::arg("min_level"), py::arg("text") = "",
           "Sets the log's level filter (10, 20, 25 script commands, 30, 40) and text filter (source or message); returns the visible lines.")
        .def_property_readonly("log_level", [](const WindowHandle& h) { return win(h).log().min_level(); },
                               "The log's level filter (10, 20, 25, 30, 40).")
        .def("script_commands", [](const WindowHandle& h) {
            std::vector<std::string> out;
            for (auto& e : win(h).log().entries())
                if (e.level == LogWidget::kScript) out.push_back(e.message.toStdString());
            return out;
        }, "The script commands the log widget shows.")
        .def_property_readonly("console_output", [](const WindowHandle& h) { return win(h).console().output_text().toStdString(); })
        .def_property_readonly("console_history", [](const WindowHandle& h) {
            std::vector<std::string> out;
            for (auto& l : win(h).console().history()) out.push_back(l.toStdString());
            return out;
        })
        .def_property("editor_text", [](const WindowHandle& h) { return win(h).editor().text().toStdString(); },
                      [](const WindowHandle& h, const std::string& t) { win(h).editor().set_text(QString::fromStdString(t)); })
        .def("open_script", [](const WindowHandle& h, const std::string& p) { return win(h).editor().open(QString::fromStdString(p)); })
        .def("save_script", [](const WindowHandle& h, const std::string& p) { return win(h).editor().save(QString::fromStdString(p)); })
        .def("run_editor", [](const WindowHandle& h) { return win(h).editor().run(); }, "Runs the editor's script; False if it raised.")
        .def("log_to_editor", [](const WindowHandle& h) {
            Q_EMIT win(h).log().send_to_editor(win(h).log().selected_script_lines().join("\n"));
        }, "Sends the log's selected script commands (all when none is selected) to the editor.")
        .def_property_readonly("toolbox_functions", [](const WindowHandle& h) {
            std::vector<std::string> out;
            for (auto* f : win(h).toolboxes().findChildren<FunctionForm*>()) out.push_back(f->plugin() + "." + f->name());
            return out;
        }, "'plugin.function' of every generated toolbox form.")
        .def_property_readonly("selection_primitives", [](const WindowHandle& h) {
            std::vector<std::string> out;
            for (auto& p : win(h).selection_toolbar().primitives()) out.push_back(p.toStdString());
            return out;
        }, "Primitive types the toolbar offers for the target objects.")
        .def_property_readonly("selection_metaphors", [](const WindowHandle& h) {
            std::vector<std::string> out;
            for (auto& p : win(h).selection_toolbar().metaphors()) out.push_back(p.toStdString());
            return out;
        }, "Metaphors offered for the current primitive.")
        .def("set_selection_tool", [](const WindowHandle& h, const std::string& primitive, const std::string& metaphor, const std::string& mode,
                                      double radius) {
            auto& bar = win(h).selection_toolbar();
            win(h).objects().refresh();
            bar.rebuild();
            if (!bar.choose(QString::fromStdString(primitive), QString::fromStdString(metaphor)))
                throw py::value_error("the toolbar offers no '" + metaphor + "' for '" + primitive + "' on the target objects");
            bar.set_mode(QString::fromStdString(mode));
            if (radius > 0) win(h).selection_tool().set_radius(radius);
        }, py::arg("primitive"), py::arg("metaphor") = "", py::arg("mode") = "select", py::arg("radius") = 0.0,
           "Chooses a selection tool as its toolbar buttons do; metaphor '' goes back to navigation.")
        .def_property_readonly("selection_tool", [](const WindowHandle& h) {
            auto& t = win(h).selection_tool();
            py::dict d;
            d["primitive"] = t.primitive().toStdString();
            d["metaphor"] = t.metaphor().toStdString();
            d["mode"] = t.mode().toStdString();
            d["radius"] = t.radius();
            d["max_angle"] = t.max_angle();
            return d;
        })
        .def("object_list", [](const WindowHandle& h) {
            py::list out;
            auto& l = win(h).objects();
            l.refresh();
            QTreeWidgetItemIterator it(&l);
            for (; *it; ++it) {
                QTreeWidgetItem* item = *it;
                QTreeWidgetItem* parent = item->parent();
                out.append(py::make_tuple(item->text(ObjectList::kName).toStdString(), item->checkState(ObjectList::kVisible) == Qt::Checked,
                                          item->checkState(ObjectList::kTarget) == Qt::Checked,
                                          parent ? parent->text(ObjectList::kName).toStdString() : std::string()));
            }
            return out;
        }, "(name, visible, target, parent name) of each row of the object list.")
        .def("object_types", [](const WindowHandle& h) {
            py::list out;
            auto& l = win(h).objects();
            l.refresh();
            for (QTreeWidgetItemIterator it(&l); *it; ++it)
                out.append(py::make_tuple((*it)->text(ObjectList::kName).toStdString(), (*it)->text(ObjectList::kType).toStdString()));
            return out;
        }, "(name, type name) of each row of the object list, as its Type column shows them.")
        .def("show_dock", [](const WindowHandle& h, const std::string& title) {
            for (QDockWidget* d : win(h).findChildren<QDockWidget*>())
                if (d->windowTitle().toStdString() == title) {
                    d->show();
                    d->raise();
                    h.app->process_events(0);
                    return;
                }
            throw py::value_error("no dock '" + title + "' (Objects, Toolboxes, Log, Python console, Script editor)");
        }, "Shows and raises a dock by its title.")
        .def("edit_actions", [](const WindowHandle& h) {
            win(h).history().refresh();
            py::dict out;
            for (QAction* a : win(h).findChildren<QAction*>()) {
                QString t = a->text().remove('&');
                for (const char* name : {"Undo", "Redo"})
                    if (t == name || t.startsWith(QString(name) + " (")) {
                        py::dict d;
                        d["text"] = a->text().toStdString();
                        d["enabled"] = a->isEnabled();
                        d["shortcut"] = a->shortcut().toString().toStdString();
                        out[QString(name).toLower().toStdString().c_str()] = d;
                    }
            }
            return out;
        }, "The Edit menu's undo and redo: {text, enabled, shortcut} each.")
        .def_property_readonly("dialogs", [](const WindowHandle& h) {
            std::vector<std::string> out;
            for (QDialog* d : win(h).findChildren<QDialog*>())
                if (d->isVisible()) out.push_back(d->windowTitle().toStdString());
            return out;
        }, "Titles of the dialogs the window shows.")
        .def_property_readonly("docks", [](const WindowHandle& h) {
            std::vector<std::string> out;
            for (QDockWidget* d : win(h).findChildren<QDockWidget*>())
                if (win(h).dockWidgetArea(d) != Qt::NoDockWidgetArea) out.push_back(d->windowTitle().toStdString());
            return out;
        }, "Titles of the docks in the window (shown or tabbed).")
        .def_property_readonly("timeline", py::cpp_function([](const WindowHandle& h) { return TimelineHandle{h.app}; }, py::keep_alive<0, 1>()),
                               "The timeline: play/pause and the frame slider of the selected skeleton.")
        .def_property("title", [](const WindowHandle& h) { return win(h).windowTitle().toStdString(); },
                      [](const WindowHandle& h, const std::string& t) { win(h).setWindowTitle(QString::fromStdString(t)); });
}

}  // namespace ofapp
