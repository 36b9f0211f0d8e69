// of.app.window.timeline: what the timeline shows, and input on it as a
// user gives it (QTest clicks on its button, drags of its slider).
#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTest>
#include <QToolButton>
#include <pybind11/stl.h>

#include "app_bindings.h"
#include "application.h"
#include "main_window.h"
#include "timeline.h"

namespace ofapp {

namespace py = pybind11;

namespace {

Timeline& timeline(const TimelineHandle& h) { return h.app->window().timeline(); }

// Where the slider's handle is drawn when it shows value v (widget coordinates).
QPoint handle_center(QSlider& s, int v) {
    QStyleOptionSlider opt;
    opt.initFrom(&s);
    opt.orientation = s.orientation();
    opt.minimum = s.minimum();
    opt.maximum = s.maximum();
    opt.sliderPosition = opt.sliderValue = v;
    opt.subControls = QStyle::SC_SliderGroove | QStyle::SC_SliderHandle;
    return s.style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, &s).center();
}

}  // namespace

void bind_timeline(py::module_& m) {
    py::class_<TimelineHandle>(m, "Timeline", "The window's timeline (of.app.window.timeline): play/pause and a frame slider.")
        .def_property_readonly("state", [](const TimelineHandle& h) {
            Timeline& t = timeline(h);
            t.refresh();
            py::dict d;
            d["skeleton"] = t.skeleton() == of::kNoObject ? py::object(py::none()) : py::object(py::int_(t.skeleton()));
            d["name"] = t.name_label()->text().toStdString();
            std::vector<std::string> names;
            for (int i = 0; i < t.animations()->count(); ++i) names.push_back(t.animations()->itemText(i).toStdString());
            d["animations"] = names;
            d["animation"] = t.animation().toStdString();
            d["last_frame"] = t.slider()->maximum();
            d["slider"] = t.slider()->value();
            d["label"] = t.frame_label()->text().toStdString();
            d["button"] = t.play_button()->text().toStdString();
            d["playing"] = t.playing();
            d["enabled"] = t.slider()->isEnabled();
            return d;
        }, "What it shows: skeleton id and name, animations, the one chosen, last frame, slider value, frame label, "
           "button text, whether its timer plays, whether it is enabled.")
        .def("click_play", [](const TimelineHandle& h) {
            QTest::mouseClick(timeline(h).play_button(), Qt::LeftButton);
            h.app->process_events(0);
        }, "Clicks play/pause.")
        .def("drag_slider", [](const TimelineHandle& h, const std::vector<int>& frames) {
            if (frames.empty()) throw py::value_error("drag_slider needs at least one frame");
            QSlider& s = *timeline(h).slider();
            QTest::mousePress(&s, Qt::LeftButton, Qt::NoModifier, handle_center(s, s.value()));
            for (int f : frames) {
                QTest::mouseMove(&s, handle_center(s, f));
                h.app->process_events(0);
            }
            QTest::mouseRelease(&s, Qt::LeftButton, Qt::NoModifier, handle_center(s, frames.back()));
            h.app->process_events(0);
        }, py::arg("frames"), "Drags the slider's handle from where it is over the positions of these frames and lets go.")
        .def("choose_animation", [](const TimelineHandle& h, const std::string& name) {
            QComboBox& c = *timeline(h).animations();
            const int i = c.findText(QString::fromStdString(name));
            if (i < 0) throw py::value_error("the timeline offers no animation '" + name + "'");
            c.setCurrentIndex(i);
            Q_EMIT c.activated(i);  // as a choice in its list
            h.app->process_events(0);
        }, py::arg("name"), "Chooses an animation as its list does.");
}

}  // namespace ofapp
