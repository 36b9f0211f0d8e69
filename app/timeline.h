#pragma once
// Timeline: the toolbar that plays a skeleton's animations. It shows the
// skeleton selected in the object list (else the one it showed, else the
// first), an animation chooser, play/pause and a frame slider. Everything
// goes through the Python scene's `scene.animation` (openflipper.animation):
// the button is toggle(), the slider scrub() (shown while dragged, one
// recorded set_frame once released), and a timer calls tick() while some
// skeleton of the scene plays, started by the button or by a script; it
// stops when nothing plays. The widgets follow the scene's updates.
#include <QToolBar>
#include <functional>
#include <pybind11/pybind11.h>

#include "openflipper/core/scene.h"

class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace ofapp {

namespace py = pybind11;

class Timeline : public QToolBar {
    Q_OBJECT
public:
    // selected: the ids selected in the object list; busy: whether a job runs (the timeline then waits).
    Timeline(of::Scene& scene, py::object py_scene, std::function<std::vector<int>()> selected, std::function<bool()> busy,
             QWidget* parent = nullptr);
    ~Timeline() override;

    void refresh();                 // the skeleton shown, its animations, the frame, the button
    void object_updated(int id);    // a pose may have changed, or a script started playing
    int skeleton() const { return skeleton_; }  // of::kNoObject when the scene has none
    QString animation() const;
    bool playing() const;           // the timer runs
    QToolButton* play_button() const { return play_; }
    QSlider* slider() const { return slider_; }
    QComboBox* animations() const { return animations_; }
    QLabel* frame_label() const { return frame_; }
    QLabel* name_label() const { return name_; }

private:
    int choose_skeleton() const;
    void toggle();
    void scrub(int frame, bool release);
    void tick();
    void show_frame();  // slider, label and button from the skeleton's pose
    py::object skeleton_object() const;

    of::Scene& scene_;
    py::object py_scene_;
    std::function<std::vector<int>()> selected_;
    std::function<bool()> busy_;
    int skeleton_ = of::kNoObject;
    bool setting_ = false;  // the widgets are being set from the scene, not by the user
    QLabel* name_ = nullptr;
    QComboBox* animations_ = nullptr;
    QToolButton* play_ = nullptr;
    QSlider* slider_ = nullptr;
    QLabel* frame_ = nullptr;
    QTimer* timer_ = nullptr;
};

}  // namespace ofapp
