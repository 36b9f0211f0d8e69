#include "timeline.h"

#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <cmath>

#include "openflipper/types/skeleton.h"
#include "python_env.h"

namespace ofapp {

namespace {
constexpr int kTickMs = 15;  // the timer's period; tick() shows the sample the wall clock is at

const of::SkeletonObject* skeleton_in(of::Scene& scene, int id) {
    return id != of::kNoObject && scene.contains(id) ? of::as_skeleton(&scene.object(id)) : nullptr;
}
}  // namespace

Timeline::Timeline(of::Scene& scene, py::object py_scene, std::function<std::vector<int>()> selected, std::function<bool()> busy,
                   QWidget* parent)
    : QToolBar("Timeline", parent), scene_(scene), py_scene_(std::move(py_scene)), selected_(std::move(selected)), busy_(std::move(busy)) {
    setObjectName("Timeline");
    name_ = new QLabel(this);
    name_->setObjectName("timeline_skeleton");
    animations_ = new QComboBox(this);
    animations_->setObjectName("timeline_animation");
    animations_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    play_ = new QToolButton(this);
    play_->setObjectName("timeline_play");
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName("timeline_slider");
    slider_->setMinimumWidth(320);
    slider_->setTracking(true);
    frame_ = new QLabel(this);
    frame_->setObjectName("timeline_frame");
    frame_->setMinimumWidth(140);
    addWidget(name_);
    addWidget(animations_);
    addWidget(play_);
    addWidget(slider_);
    addWidget(frame_);
    timer_ = new QTimer(this);
    timer_->setInterval(kTickMs);

    connect(play_, &QToolButton::clicked, this, &Timeline::toggle);
    connect(animations_, &QComboBox::activated, this, [this] { show_frame(); });
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (!setting_) scrub(v, !slider_->isSliderDown());  // a click on the groove or a key: released at once
    });
    connect(slider_, &QSlider::sliderReleased, this, [this] { scrub(slider_->value(), true); });
    connect(timer_, &QTimer::timeout, this, &Timeline::tick);
    refresh();
}

Timeline::~Timeline() {
    py::gil_scoped_acquire gil;
    py_scene_ = py::object();
}

QString Timeline::animation() const { return animations_->currentText(); }

bool Timeline::playing() const { return timer_->isActive(); }

int Timeline::choose_skeleton() const {
    for (int id : selected_())
        if (skeleton_in(scene_, id)) return id;
    if (skeleton_in(scene_, skeleton_)) return skeleton_;
    for (of::ObjectId id : scene_.ids())
        if (skeleton_in(scene_, id)) return id;
    return of::kNoObject;
}

py::object Timeline::skeleton_object() const { return py_scene_.attr("object")(skeleton_); }

void Timeline::refresh() {
    skeleton_ = choose_skeleton();
    const of::SkeletonObject* s = skeleton_in(scene_, skeleton_);
    setting_ = true;
    const QString keep = animations_->currentText();
    animations_->clear();
    if (s) {
        for (auto& [name, a] : s->animations()) animations_->addItem(QString::fromStdString(name));
        const QString shown = QString::fromStdString(s->pose().animation);
        const int i = animations_->findText(shown.isEmpty() ? keep : shown);
        animations_->setCurrentIndex(std::max(i, 0));
    }
    setting_ = false;
    name_->setText(s ? QString::fromStdString(s->name()) : QString("no skeleton"));
    for (QWidget* w : std::initializer_list<QWidget*>{animations_, play_, slider_}) w->setEnabled(s && !s->animations().empty());
    show_frame();
}

void Timeline::show_frame() {
    const of::SkeletonObject* s = skeleton_in(scene_, skeleton_);
    const std::string anim = animation().toStdString();
    const bool has = s && s->animation(anim) != nullptr;
    const size_t n = has ? s->n_frames(anim) : 0;
    const bool shown = has && s->pose().animation == anim;
    setting_ = true;
    slider_->setRange(0, n ? int(n) - 1 : 0);
    if (!slider_->isSliderDown()) slider_->setValue(shown ? int(std::lround(s->pose().frame)) : 0);
    setting_ = false;
    if (!has) frame_->setText(QString());
    else if (!shown) frame_->setText(QString("rest pose / %1 frames").arg(n));
    else frame_->setText(QString("frame %1 / %2").arg(s->pose().frame, 0, 'g', 6).arg(n - 1));
    play_->setText(playing() ? "Pause" : "Play");
}

void Timeline::object_updated(int id) {
    if (!skeleton_in(scene_, id)) return;
    if (id == skeleton_) show_frame();
    if (!timer_->isActive()) {  // a script may have started playing
        bool any = false;
        with_python("timeline", [&] { any = py_scene_.attr("animation").attr("any_playing")().cast<bool>(); });
        if (any) timer_->start();
        play_->setText(playing() ? "Pause" : "Play");
    }
}

void Timeline::toggle() {
    if (!skeleton_in(scene_, skeleton_)) return;
    bool any = false;
    with_python("timeline play/pause", [&] {
        py::object control = py_scene_.attr("animation");
        control.attr("toggle")(skeleton_object(), animation().toStdString());
        any = control.attr("any_playing")().cast<bool>();
    });
    if (any) timer_->start();
    else timer_->stop();
    show_frame();
}

void Timeline::scrub(int frame, bool release) {
    if (!skeleton_in(scene_, skeleton_) || animation().isEmpty()) return;
    with_python("timeline scrub", [&] {
        py_scene_.attr("animation").attr("scrub")(skeleton_object(), frame, animation().toStdString(), py::arg("release") = release);
    });
    show_frame();
}

void Timeline::tick() {
    if (busy_()) return;  // a job may be writing the skeleton: the next tick catches up
    bool any = false;
    with_python("timeline", [&] {
        py::object control = py_scene_.attr("animation");
        control.attr("tick")();
        any = control.attr("any_playing")().cast<bool>();
    });
    if (!any) timer_->stop();
    show_frame();
}

}  // namespace ofapp
