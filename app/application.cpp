#include "application.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QSurfaceFormat>
#include <QThread>
#include <QTimer>
#include <cstdlib>

#include "job_tracker.h"
#include "main_window.h"
#include "openflipper/core/logger.h"
#include "python_env.h"
#include "window_view.h"
#include "viewport_widget.h"

namespace ofapp {

namespace {
int g_argc = 1;
char g_arg0[] = "openflipper-app";
char* g_argv[] = {g_arg0, nullptr};
}  // namespace

Application::Application(py::object scene, py::object console, py::object attach_view, int width, int height, const std::string& layout)
    : scene_(scene.cast<std::shared_ptr<of::Scene>>()),
      py_scene_(std::move(scene)),
      console_(std::move(console)),
      attach_view_(std::move(attach_view)),
      width_(width),
      height_(height),
      layout_(layout) {
    if (QCoreApplication::instance()) throw std::runtime_error("a Qt application already runs in this process");
    if (!layout.empty()) of::parse_layout(layout);  // a bad name fails before any window exists
    // Core profile 4.3+ (the renderers use storage buffers); Mesa and vendor drivers give their newest.
    QSurfaceFormat fmt;
    fmt.setRenderableType(QSurfaceFormat::OpenGL);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    fmt.setVersion(4, 3);
    fmt.setDepthBufferSize(24);
    // Not forward-compatible (Qt's default otherwise), as the headless EGL context: there glLineWidth > 1
    // is an error, and selected edges and thick lines would be drawn 1 px wide.
    fmt.setOption(QSurfaceFormat::DeprecatedFunctions);
    QCoreApplication::setOrganizationName("openflipper");
    QCoreApplication::setApplicationName("openflipper-app");
    // Stereo buffers (quad_buffer stereo) only when asked: some drivers have no stereo visual, and Qt then
    // falls back to the nearest format (the context's format().stereo() says what was granted).
    const char* env = std::getenv("OPENFLIPPER_STEREO_BUFFERS");
    if (env ? std::string(env) == "1" : QSettings().value("view/stereo_buffers", false).toBool()) fmt.setStereo(true);
    QSurfaceFormat::setDefaultFormat(fmt);
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);  // the viewport panes and the render context: one group
    qapp_ = std::make_unique<QApplication>(g_argc, g_argv);
    if (layout_.empty()) {  // not asked for: the one the last session ended with (QSettings)
        layout_ = QSettings().value("view/layout", "single").toString().toStdString();
        try {
            of::parse_layout(layout_);
        } catch (const std::exception&) {
            layout_ = "single";  // a preference file from elsewhere
        }
    }
}

Application::~Application() {
    window_.reset();
    qapp_.reset();
}

MainWindow& Application::window() {
    // Every of.app call goes through here: widgets live on the GUI thread only.
    if (QThread::currentThread() != qapp_->thread())
        throw std::runtime_error("of.app works on the app's main thread only (the one running the window, its scripts and "
                                 "console), not from other threads");
    if (!window_) throw std::runtime_error("the app's window is closed");
    return *window_;
}

py::object Application::view() {
    window();  // the GUI thread, a window: or a clear error
    if (!view_) view_ = attach_view_(py_scene_, py::cast(WindowView{this}));
    return view_;
}

void Application::quit(int code) {
    exit_code_ = code;
    QTimer::singleShot(0, qapp_.get(), [] { QApplication::exit(); });
}

void Application::process_events(double seconds) {
    python_ran();  // the script that calls this may have moved a camera
    py::gil_scoped_release nogil;
    QElapsedTimer t;
    t.start();
    do {
        QCoreApplication::sendPostedEvents();
        QApplication::processEvents(QEventLoop::AllEvents, 20);
        if (seconds > 0) QThread::msleep(2);
    } while (t.elapsed() < seconds * 1000);
}

bool Application::wait_jobs(double timeout_s) {
    QElapsedTimer t;
    t.start();
    while (window().jobs().running() > 0) {
        if (timeout_s >= 0 && t.elapsed() > timeout_s * 1000) return false;
        process_events(0.01);
    }
    process_events(0);
    return true;
}

bool Application::wait_for_gl(double timeout_s) {
    QElapsedTimer t;
    t.start();
    ViewportWidget& v = window().viewports();
    while (!v.gl_ready() && v.gl_error().empty() && t.elapsed() < timeout_s * 1000) process_events(0.01);
    return v.gl_ready();
}

void Application::run_script(const std::string& path, const std::vector<std::string>& argv, bool quit_after) {
    bool ok = with_python("script " + path, [&] {
        try {
            py::list args;
            for (auto& a : argv) args.append(a);
            py::module_::import("sys").attr("argv") = args;
            py_scene_.attr("run_script")(path, args);
        } catch (py::error_already_set& e) {
            if (!e.matches(PyExc_SystemExit)) throw;
            py::object code = e.value().attr("code");
            quit(code.is_none() ? 0 : py::isinstance<py::int_>(code) ? code.cast<int>() : 1);
        }
    });
    if (quit_after) quit(ok ? exit_code_ : 1);
}

int Application::run(const std::vector<std::string>& files, const std::string& script, const std::vector<std::string>& script_argv,
                     bool quit_after_script) {
    window_ = std::make_unique<MainWindow>(*scene_, py_scene_, console_, of::parse_layout(layout_));
    window_->resize(width_, height_);
    window_->show();
    if (!wait_for_gl(20)) of::log().error("app", "the window's OpenGL context did not come up: " + window_->viewports().gl_error());
    QStringList paths;
    for (auto& f : files) paths << QString::fromStdString(f);
    if (!paths.isEmpty()) window_->load(paths);
    // Python plug-ins' panels and actions (Plugin.init_ui), now and after each later (re)load.
    with_python("plug-in UI", [] { py::module_::import("openflipper.app_ui").attr("window_ready")(); });
    if (!script.empty())
        QTimer::singleShot(0, window_.get(), [this, script, script_argv, quit_after_script] { run_script(script, script_argv, quit_after_script); });
    {
        py::gil_scoped_release nogil;
        QApplication::exec();
    }
    window_->save_preferences();  // also when a script quit (no close event then)
    with_python("plug-in UI", [] { py::module_::import("openflipper.app_ui").attr("window_closed")(); });
    window_.reset();
    view_ = py::object();
    size_t errors = of::log().count(of::LogLevel::Error);
    if (errors) std::fprintf(stderr, "openflipper-app: %zu error(s) were logged\n", errors);
    return exit_code_;
}

}  // namespace ofapp
