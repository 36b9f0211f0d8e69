#include "main_window.h"

#include <QActionGroup>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>

#include "devices_panel.h"
#include "edit_history.h"
#include "network_panel.h"
#include "event_pump.h"
#include "job_tracker.h"
#include "log_feed.h"
#include "log_widget.h"
#include "object_list.h"
#include "openflipper/core/command_script.h"
#include "openflipper/core/logger.h"
#include "openflipper/render/renderer.h"
#include "openflipper/render/stereo.h"
#include "openflipper/scenegraph/draw_mode.h"
#include "python_console.h"
#include "python_env.h"
#include "scene_events.h"
#include "script_editor.h"
#include "script_ui.h"
#include "selection_tool.h"
#include "selection_toolbar.h"
#include "snapshot.h"
#include "timeline.h"
#include "toolbox.h"
#include "viewport_widget.h"

namespace ofapp {

namespace {
constexpr int kMaxRecent = 10;
const char* kFileFilter = "Meshes and point clouds (*.off *.obj *.ply *.stl *.om *.xyz *.pts);;Skeletons (*.bvh);;All files (*)";

// Empties a menu whose action may be running right now: deleted on the next turn, not under it.
void clear_later(QMenu* menu) {
    for (QAction* a : menu->actions()) {
        menu->removeAction(a);
        if (a->parent() == menu || !a->parent()) a->deleteLater();
    }
    for (auto* g : menu->findChildren<QActionGroup*>(QString(), Qt::FindDirectChildrenOnly)) g->deleteLater();
}

QDockWidget* dock(QMainWindow* w, const QString& title, QWidget* content, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, w);
    d->setObjectName(title);
    d->setWidget(content);
    w->addDockWidget(area, d);
    return d;
}
}  // namespace

MainWindow::MainWindow(of::Scene& scene, py::object py_scene, py::object console, of::Layout layout, QWidget* parent)
    : QMainWindow(parent), scene_(scene), py_scene_(std::move(py_scene)) {
    setWindowTitle("openflipper");
    setAcceptDrops(true);
    events_ = new SceneEvents(scene, this);
    new EventPump(scene, this);  // queued events (devices, jobs) reach their subscribers on this thread
    jobs_ = new JobTracker(scene, this);
    history_ = new EditHistory(scene, py_scene_, this);

    viewports_ = new ViewportWidget(scene, layout, this);
    viewports_->setObjectName("viewports");
    viewports_->set_pause_check([this] { return jobs_->running() > 0; });
    setCentralWidget(viewports_);
    // Repaints follow events (scene events below, input, view setters); Python that ran may have moved a camera.
    set_python_ran_listener([this] { viewports_->repaint_if_view_changed(); });

    tool_ = new SelectionTool(this);
    tool_->set_handler([this](const SelectionRequest& r) { select(r); });
    viewports_->set_selection_tool(tool_);
    connect(tool_, &SelectionTool::changed, viewports_, [this] { viewports_->update(); });

    objects_ = new ObjectList(scene, py_scene_, this);
    objects_->setMinimumWidth(200);
    objects_->set_busy_check([this] { return jobs_->running() > 0; });
    toolboxes_ = new ToolboxPanel(scene, *jobs_, this);
    log_ = new LogWidget(this);
    console_ = new PythonConsole(std::move(console), this);
    editor_ = new ScriptEditor(*console_, this);

    auto* d_objects = dock(this, "Objects", objects_, Qt::LeftDockWidgetArea);
    auto* d_tools = dock(this, "Toolboxes", toolboxes_, Qt::RightDockWidgetArea);
    tabifyDockWidget(d_tools, dock(this, "Devices", new DevicesPanel(this), Qt::RightDockWidgetArea));
    tabifyDockWidget(d_tools, dock(this, "Network", new NetworkPanel(this), Qt::RightDockWidgetArea));
    d_tools->raise();
    auto* d_log = dock(this, "Log", log_, Qt::BottomDockWidgetArea);
    auto* d_console = dock(this, "Python console", console_, Qt::BottomDockWidgetArea);
    auto* d_editor = dock(this, "Script editor", editor_, Qt::BottomDockWidgetArea);
    tabifyDockWidget(d_log, d_console);
    tabifyDockWidget(d_console, d_editor);
    d_log->raise();
    resizeDocks({d_objects, d_tools}, {260, 320}, Qt::Horizontal);
    resizeDocks({d_log}, {200}, Qt::Vertical);

    selection_bar_ = new SelectionToolbar(scene, *tool_, [this](const QString& op, const QString& p) { selection_operation(op, p); }, this);
    addToolBar(Qt::TopToolBarArea, selection_bar_);
    timeline_ = new Timeline(scene, py_scene_, [this] { return objects_->selected_ids(); }, [this] { return jobs_->running() > 0; }, this);
    addToolBar(Qt::BottomToolBarArea, timeline_);

    build_menus();
    script_ui_ = new ScriptUi(*this);

    LogFeed::instance().start();  // openflipper.app.main started it before plug-ins loaded: their records come first
    LogFeed::instance().attach(log_, [this](int level, const QString& src, const QString& msg) { log_->add(level, src, msg); });
    connect(events_, &SceneEvents::command_recorded, log_, &LogWidget::add_command);
    connect(events_, &SceneEvents::command_recorded, history_, [this](qulonglong seq) { history_->command_recorded(seq); });
    log_->set_full_line([this](qulonglong seq) {  // the replayable line, arrays encoded, when it is copied
        for (auto& c : scene_.recorder().commands())
            if (c->seq == seq) return QString::fromStdString(of::script_line(*c));
        return QString();
    });
    connect(events_, &SceneEvents::objects_changed, this, &MainWindow::scene_changed);
    connect(events_, &SceneEvents::object_updated, viewports_, [this] { viewports_->update(); });
    connect(events_, &SceneEvents::object_updated, timeline_, [this](int id) { timeline_->object_updated(id); });
    connect(events_, &SceneEvents::object_updated, objects_, [this](int id) { objects_->object_updated(id); });
    connect(objects_, &QTreeWidget::itemSelectionChanged, timeline_, &Timeline::refresh);
    connect(objects_, &ObjectList::changed_by_user, this, &MainWindow::scene_changed);
    connect(objects_, &ObjectList::save_requested, this, &MainWindow::save_object);
    connect(objects_, &ObjectList::save_as_requested, this, &MainWindow::save_object_as);
    connect(log_, &LogWidget::send_to_editor, this, [this, d_editor](const QString& t) {
        editor_->append_text(t);
        d_editor->raise();
    });
    connect(console_, &PythonConsole::executed, this, &MainWindow::scene_changed);
    connect(jobs_, &JobTracker::running_changed, this, [this](int n) {
        statusBar()->showMessage(n ? QString("%1 job(s) running").arg(n) : QString("ready"));
        viewports_->update();
    });
    connect(viewports_, &ViewportWidget::active_changed, this, &MainWindow::rebuild_view_menus);
    connect(viewports_, &ViewportWidget::layout_changed, this, &MainWindow::rebuild_view_menus);
    connect(events_, &SceneEvents::plugins_changed, this, [this] {  // plug-ins (re)loaded from the console
        toolboxes_->rebuild_if_changed();
        selection_bar_->rebuild();
    });
    statusBar()->showMessage("ready");
    restore_preferences();
}

MainWindow::~MainWindow() {
    set_python_ran_listener({});
    LogFeed::instance().detach();
    jobs_->cancel_all();
    jobs_->wait_all(30);
    py::gil_scoped_acquire gil;
    py_scene_ = py::object();
}

void MainWindow::build_menus() {
    QMenu* file = menuBar()->addMenu("&File");
    file->addAction("&Open...", QKeySequence::Open, this, &MainWindow::open_dialog);
    recent_menu_ = file->addMenu("Recent files");
    rebuild_recent_menu();
    file->addAction("&Save", QKeySequence::Save, this, [this] { save_object(current_object()); });
    file->addAction("Save &as...", QKeySequence::SaveAs, this, [this] { save_object_as(current_object()); });
    file->addSeparator();
    file->addAction("Save session...", this, [this] {
        QString p = QFileDialog::getSaveFileName(this, "Save session", "session.ofs", "Sessions (*.ofs);;All files (*)");
        if (!p.isEmpty()) with_python("save session", [&] { py::module_::import("openflipper.app").attr("save_session")(p.toStdString()); });
    });
    file->addAction("Open session...", this, [this] {
        QString p = QFileDialog::getOpenFileName(this, "Open session", QString(), "Sessions (*.ofs);;All files (*)");
        if (!p.isEmpty())
            with_python("open session", [&] { py::module_::import("openflipper.app").attr("restore_session")(p.toStdString()); }, true);
    });
    file->addSeparator();
    file->addAction("Snapshot of the view...", this, &MainWindow::snapshot_view_dialog);
    file->addAction("Snapshot of the window...", this, &MainWindow::snapshot_window_dialog);
    file->addAction("Save high-resolution snapshot...", this, &MainWindow::snapshot_high_res_dialog);
    file->addSeparator();
    file->addAction("Open script...", this, [this] {
        QString p = QFileDialog::getOpenFileName(this, "Open script", QString(), "Python (*.py)");
        if (!p.isEmpty()) editor_->open(p);
    });
    file->addSeparator();
    file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu("&Edit");
    QAction* undo = edit->addAction("&Undo", QKeySequence::Undo, this, [this] {
        if (!jobs_->running()) history_->undo();  // a job may be writing the object
    });
    QAction* redo = edit->addAction("&Redo", QKeySequence::Redo, this, [this] {
        if (!jobs_->running()) history_->redo();
    });
    history_->set_actions(undo, redo);

    QMenu* view = menuBar()->addMenu("&View");
    auto* layouts = new QActionGroup(this);
    int key = 1;
    for (of::Layout l : {of::Layout::Single, of::Layout::Horizontal, of::Layout::Vertical, of::Layout::Quad}) {
        QAction* a = view->addAction(QString("Layout: %1").arg(of::layout_name(l)), [this, l] { set_layout(l); });
        a->setShortcut(QKeySequence(QString("Ctrl+%1").arg(key++)));
        a->setCheckable(true);
        a->setChecked(viewports_->view().layout() == l);
        layouts->addAction(a);
    }
    view->addAction("Maximize the active viewport (double click)", [this] {
        int a = viewports_->active();
        viewports_->set_maximized(viewports_->maximized() == a ? -1 : a);
    });
    view->addSeparator();
    view->addAction("View all (A)", [this] { viewports_->view_all(viewports_->active()); });
    view->addAction("View all in every viewport", [this] { viewports_->view_all(-1); });
    QAction* pointer = view->addAction("3D pointer follows the mouse", [this](bool on) { viewports_->set_pointer_follows(on); });
    pointer->setCheckable(true);
    pointer->setObjectName("pointer_follows");
    view->addSeparator();
    projection_menu_ = view->addMenu("Projection");
    stereo_menu_ = view->addMenu("Stereo");
    renderer_menu_ = view->addMenu("Renderer");
    draw_mode_menu_ = view->addMenu("Draw modes");
    post_menu_ = view->addMenu("Post-processors");
    rebuild_view_menus();
    connect(view, &QMenu::aboutToShow, this, &MainWindow::rebuild_view_menus);  // Python may have changed the viewport

    QMenu* windows = menuBar()->addMenu("&Windows");
    for (QDockWidget* d : findChildren<QDockWidget*>()) windows->addAction(d->toggleViewAction());
    windows->addAction(selection_bar_->toggleViewAction());
    windows->addAction(timeline_->toggleViewAction());
}

void MainWindow::rebuild_view_menus() {
    if (!renderer_menu_) return;
    size_t i = size_t(viewports_->active());
    of::Viewport& vp = viewports_->viewport(i);
    QString which = QString(" (viewport %1)").arg(i);
    renderer_menu_->setTitle("Renderer" + which);
    draw_mode_menu_->setTitle("Draw modes" + which);
    post_menu_->setTitle("Post-processors" + which);
    projection_menu_->setTitle("Projection" + which);
    stereo_menu_->setTitle("Stereo" + which);
    if (auto* a = findChild<QAction*>("pointer_follows")) a->setChecked(viewports_->pointer_follows());  // of.app.window.pointer too

    clear_later(renderer_menu_);
    auto* group = new QActionGroup(renderer_menu_);
    for (const std::string& name : of::renderer_names()) {
        QAction* a = renderer_menu_->addAction(QString::fromStdString(name), [this, name] {
            try {
                viewports_->view().set_renderer(size_t(viewports_->active()), name);
            } catch (const std::exception& e) {
                of::log().error("app", e.what());
            }
            viewports_->update();
        });
        a->setCheckable(true);
        a->setChecked(vp.renderer == name);
        group->addAction(a);
    }
    clear_later(draw_mode_menu_);
    for (const std::string& name : of::draw_mode_names()) {
        of::DrawMode m = of::parse_draw_mode(name);
        QAction* a = draw_mode_menu_->addAction(QString::fromStdString(name), [this, m](bool on) {
            of::Viewport& v = viewports_->viewport(size_t(viewports_->active()));
            auto bits = uint32_t(v.draw_mode);
            bits = on ? bits | uint32_t(m) : bits & ~uint32_t(m);
            if (bits != 0) v.draw_mode = of::DrawMode(bits);  // at least one mode stays
            viewports_->update();
        });
        a->setCheckable(true);
        a->setChecked(of::has(vp.draw_mode, m));
    }
    clear_later(post_menu_);
    for (const std::string& name : of::post_processor_names()) {
        QAction* a = post_menu_->addAction(QString::fromStdString(name), [this, name](bool on) {
            size_t k = size_t(viewports_->active());
            auto list = viewports_->viewport(k).post_processors;
            list.erase(std::remove(list.begin(), list.end(), name), list.end());
            if (on) list.push_back(name);
            try {
                viewports_->view().set_post_processors(k, list);
            } catch (const std::exception& e) {
                of::log().error("app", e.what());
            }
            viewports_->update();
        });
        a->setCheckable(true);
        a->setChecked(std::find(vp.post_processors.begin(), vp.post_processors.end(), name) != vp.post_processors.end());
    }
    clear_later(projection_menu_);
    auto* proj = new QActionGroup(projection_menu_);
    bool ortho = vp.camera->projection() == of::Camera::Projection::Orthographic;
    QAction* persp = projection_menu_->addAction("Perspective", [this] {
        viewports_->viewport(size_t(viewports_->active())).camera->perspective(45);
        viewports_->update();
    });
    QAction* orth = projection_menu_->addAction("Orthographic", [this] {
        viewports_->viewport(size_t(viewports_->active())).camera->orthographic();
        viewports_->update();
    });
    for (QAction* a : {persp, orth}) {
        a->setCheckable(true);
        proj->addAction(a);
    }
    (ortho ? orth : persp)->setChecked(true);
    clear_later(stereo_menu_);
    auto* stereo = new QActionGroup(stereo_menu_);
    for (of::StereoMode m : {of::StereoMode::Off, of::StereoMode::Anaglyph, of::StereoMode::AnaglyphDubois, of::StereoMode::SideBySide,
                             of::StereoMode::TopBottom}) {
        QAction* a = stereo_menu_->addAction(of::stereo_mode_name(m), [this, m] {
            viewports_->set_quad_buffer(size_t(viewports_->active()), false);
            viewports_->viewport(size_t(viewports_->active())).stereo = m;
            viewports_->update();
        });
        a->setCheckable(true);
        a->setChecked(vp.stereo == m && !viewports_->quad_buffer(i));
        stereo->addAction(a);
    }
    std::string why = viewports_->quad_buffer_unavailable();
    QAction* quad = stereo_menu_->addAction(why.empty() ? "quad_buffer" : "quad_buffer (unavailable)", [this] {
        try {
            viewports_->set_quad_buffer(size_t(viewports_->active()), true);
        } catch (const std::exception&) {  // logged with its reason
        }
    });
    quad->setObjectName("stereo_quad_buffer");
    quad->setCheckable(true);
    quad->setChecked(viewports_->quad_buffer(i));
    quad->setEnabled(why.empty());
    quad->setToolTip(QString::fromStdString(why));
    stereo->addAction(quad);
}

void MainWindow::set_layout(of::Layout layout) {
    viewports_->set_layout(layout);
    rebuild_view_menus();
}

int MainWindow::load(const QStringList& paths) {
    int loaded = 0;
    for (const QString& p : paths) {
        bool ok = with_python("load " + p.toStdString(), [&] { py_scene_.attr("load")(p.toStdString()); }, true);
        if (ok) {
            ++loaded;
            add_recent(QFileInfo(p).absoluteFilePath());
        }
    }
    scene_changed();
    return loaded;
}

bool MainWindow::save(int id, const QString& path) {
    if (id == of::kNoObject) {
        of::log().warning("app", "save: no object selected");
        return false;
    }
    bool ok = with_python("save " + path.toStdString(), [&] { py_scene_.attr("save")(py_scene_.attr("object")(id), path.toStdString()); }, true);
    if (ok) {
        of::log().info("app", "saved object " + std::to_string(id) + " to " + path.toStdString());
        add_recent(QFileInfo(path).absoluteFilePath());
    }
    return ok;
}

void MainWindow::save_object(int id) {
    if (id == of::kNoObject) return;
    std::string src = scene_.object(id).source_path();
    if (src.empty()) return save_object_as(id);
    save(id, QString::fromStdString(src));
}

void MainWindow::save_object_as(int id) {
    if (id == of::kNoObject) return;
    QString p = QFileDialog::getSaveFileName(this, "Save object as", QString::fromStdString(scene_.object(id).source_path()), kFileFilter);
    if (!p.isEmpty()) save(id, p);
}

int MainWindow::current_object() const {
    for (int id : objects_->selected_ids())
        if (scene_.contains(id) && scene_.object(id).type_name() != "Group") return id;
    for (of::ObjectId id : scene_.ids())
        if (scene_.object(id).target() && scene_.object(id).type_name() != "Group") return id;
    return of::kNoObject;
}

QStringList MainWindow::recent_files() const { return QSettings().value("recent_files").toStringList(); }

void MainWindow::add_recent(const QString& path) {
    QStringList list = recent_files();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent) list.removeLast();
    QSettings().setValue("recent_files", list);
    rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
    clear_later(recent_menu_);  // a recent-file action may be what runs now
    for (const QString& p : recent_files()) recent_menu_->addAction(p, [this, p] { load({p}); });
    recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

void MainWindow::scene_changed() {
    objects_->refresh();
    toolboxes_->refresh_objects();
    selection_bar_->rebuild();
    timeline_->refresh();
    bool has = !scene_.ids().empty();
    if (has && !had_objects_) viewports_->view_all(-1);  // the first objects: frame them everywhere
    had_objects_ = has;
    viewports_->update();
}

void MainWindow::select(const SelectionRequest& r) {
    if (jobs_->running()) {  // the job may be writing the very object
        of::log().warning("selection", "wait for the running job before selecting");
        return;
    }
    with_python("selection", [&] {
        py::list poly;
        for (const QPointF& p : r.polygon) poly.append(py::make_tuple(p.x(), p.y()));
        py::object point = r.point ? py::object(py::make_tuple(r.point->x(), r.point->y())) : py::object(py::none());
        py::module_::import("openflipper.app").attr("interactive_select")(
            r.viewport, r.primitive.toStdString(), r.metaphor.toStdString(), r.mode.toStdString(), poly, point, r.radius, r.max_angle);
    });
    viewports_->update();
}

void MainWindow::selection_operation(const QString& op, const QString& primitive) {
    with_python("selection " + op.toStdString(), [&] {
        py::module_::import("openflipper.app").attr("selection_operation")(op.toStdString(), primitive.toStdString());
    });
    viewports_->update();
}

void MainWindow::open_dialog() {
    QStringList paths = QFileDialog::getOpenFileNames(this, "Open", QString(), kFileFilter);
    if (!paths.isEmpty()) load(paths);
}

void MainWindow::snapshot_view_dialog() {
    QString p = QFileDialog::getSaveFileName(this, "Snapshot of the view", "view.png", "PNG (*.png)");
    if (p.isEmpty()) return;
    try {
        write_png(p, grab_viewport(*viewports_, size_t(viewports_->active())));
        of::log().info("app", "wrote " + p.toStdString());
    } catch (const std::exception& e) {
        of::log().error("app", std::string("snapshot: ") + e.what());
    }
}

void MainWindow::snapshot_window_dialog() {
    QString p = QFileDialog::getSaveFileName(this, "Snapshot of the window", "window.png", "PNG (*.png)");
    if (p.isEmpty()) return;
    try {
        write_png(p, grab_widget(*this));
        of::log().info("app", "wrote " + p.toStdString());
    } catch (const std::exception& e) {
        of::log().error("app", std::string("snapshot: ") + e.what());
    }
}

void MainWindow::snapshot_high_res_dialog() {
    QDialog ask(this);
    ask.setWindowTitle("High-resolution snapshot");
    auto* form = new QFormLayout(&ask);
    auto side = [&](int value) {
        auto* b = new QSpinBox(&ask);
        b->setRange(1, 65536);
        b->setValue(std::max(1, value));
        return b;
    };
    const of::View& v = viewports_->view();
    QSpinBox *w = side(4 * v.width()), *h = side(4 * v.height()), *tile = side(0);
    tile->setRange(0, 65536);
    tile->setValue(0);
    tile->setSpecialValueText("the GL limit");
    form->addRow("Width", w);
    form->addRow("Height", h);
    form->addRow("Largest tile", tile);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &ask);
    connect(buttons, &QDialogButtonBox::accepted, &ask, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &ask, &QDialog::reject);
    form->addRow(buttons);
    if (ask.exec() != QDialog::Accepted) return;
    QString p = QFileDialog::getSaveFileName(this, "High-resolution snapshot", "view_large.png", "PNG (*.png)");
    if (p.isEmpty()) return;
    try {
        write_png(p, grab_view_tiled(*viewports_, w->value(), h->value(), tile->value()));
        of::log().info("app", "wrote " + p.toStdString() + " (" + std::to_string(w->value()) + "x" + std::to_string(h->value()) + ")");
    } catch (const std::exception& e) {
        of::log().error("app", std::string("snapshot: ") + e.what());
    }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
    QStringList paths;
    for (const QUrl& u : e->mimeData()->urls())
        if (u.isLocalFile()) paths << u.toLocalFile();
    if (!paths.isEmpty()) {
        load(paths);
        e->acceptProposedAction();
    }
}

void MainWindow::save_preferences() const {
    QSettings s;
    s.setValue("window/state", saveState());
    s.setValue("view/layout", QString(of::layout_name(viewports_->view().layout())));
    QVariantList split;
    for (auto& sizes : viewports_->split_sizes()) split << QVariant(QVariantList{sizes[0], sizes[1]});
    s.setValue("view/split_sizes", split);
    s.setValue("log/min_level", log_->min_level());
}

void MainWindow::restore_preferences() {
    QSettings s;
    if (s.contains("window/state")) restoreState(s.value("window/state").toByteArray());
    std::vector<std::vector<int>> split;
    for (const QVariant& v : s.value("view/split_sizes").toList()) {
        QVariantList pair = v.toList();
        if (pair.size() == 2) split.push_back({pair[0].toInt(), pair[1].toInt()});
    }
    try {
        if (!split.empty()) viewports_->set_split_sizes(split);
    } catch (const std::exception&) {  // saved for another layout: the equal split stays
    }
    if (s.contains("log/min_level")) {
        try {
            log_->set_min_level(s.value("log/min_level").toInt());
        } catch (const std::exception&) {  // a value this version does not offer: the default stays
        }
    }
}

void MainWindow::closeEvent(QCloseEvent* e) {
    save_preferences();
    if (jobs_->running()) {
        of::log().info("app", "cancelling running jobs before closing");
        jobs_->cancel_all();
        jobs_->wait_all(30);
    }
    e->accept();
}

}  // namespace ofapp
