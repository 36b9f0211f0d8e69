#pragma once
// MainWindow: the viewports in the middle; docks for the object list, the
// generated toolboxes, the log, the Python console and the script editor;
// the selection toolbar; the timeline (timeline.h) below the viewports; what scripts
// add at run time (script_ui.h); menus for files (open, recent, save, save as,
// snapshots, tiled high-resolution ones included), the layout, the 3D
// pointer and each viewport's renderer, draw modes, post-processors,
// projection and stereo mode. Files dropped on the window are loaded.
#include <QMainWindow>
#include <QStringList>
#include <pybind11/pybind11.h>

#include "openflipper/core/scene.h"
#include "openflipper/scenegraph/viewport.h"

class QMenu;

namespace ofapp {

namespace py = pybind11;

class EditHistory;
class JobTracker;
class LogWidget;
class ObjectList;
class PythonConsole;
class SceneEvents;
class ScriptUi;
class ScriptEditor;
class SelectionTool;
class Timeline;
class SelectionToolbar;
class ToolboxPanel;
class ViewportWidget;
struct SelectionRequest;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(of::Scene& scene, py::object py_scene, py::object console, of::Layout layout, QWidget* parent = nullptr);
    ~MainWindow() override;

    // Loads through scene.load (logged); a failure is logged, the rest still load. Returns how many loaded.
    int load(const QStringList& paths);
    bool save(int id, const QString& path);  // through scene.save; remembers the path
    void save_object(int id);                // to its file, or asks (save as)
    void save_object_as(int id);
    QStringList recent_files() const;
    // Preferences kept between sessions (QSettings): dock arrangement, viewport layout, log level (recent files apart).
    void save_preferences() const;
    void set_layout(of::Layout layout);
    // Runs a selection request through openflipper.app.interactive_select (scene.select, logged).
    void select(const SelectionRequest& r);
    void selection_operation(const QString& op, const QString& primitive);

    ViewportWidget& viewports() { return *viewports_; }
    ObjectList& objects() { return *objects_; }
    ToolboxPanel& toolboxes() { return *toolboxes_; }
    SelectionToolbar& selection_toolbar() { return *selection_bar_; }
    SelectionTool& selection_tool() { return *tool_; }
    Timeline& timeline() { return *timeline_; }
    PythonConsole& console() { return *console_; }
    ScriptEditor& editor() { return *editor_; }
    LogWidget& log() { return *log_; }
    JobTracker& jobs() { return *jobs_; }
    ScriptUi& script_ui() { return *script_ui_; }
    EditHistory& history() { return *history_; }

protected:
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;
    void closeEvent(QCloseEvent* e) override;

private:
    void build_menus();
    void restore_preferences();
    void rebuild_view_menus();  // checks follow the active viewport
    void add_recent(const QString& path);
    void rebuild_recent_menu();
    void scene_changed();
    int current_object() const;  // selected in the list, else the first target
    void open_dialog();
    void snapshot_view_dialog();
    void snapshot_window_dialog();
    void snapshot_high_res_dialog();  // asks for the size, then the file

    of::Scene& scene_;
    py::object py_scene_;
    SceneEvents* events_ = nullptr;
    JobTracker* jobs_ = nullptr;
    ViewportWidget* viewports_ = nullptr;
    ObjectList* objects_ = nullptr;
    ToolboxPanel* toolboxes_ = nullptr;
    SelectionTool* tool_ = nullptr;
    SelectionToolbar* selection_bar_ = nullptr;
    Timeline* timeline_ = nullptr;
    PythonConsole* console_ = nullptr;
    ScriptEditor* editor_ = nullptr;
    LogWidget* log_ = nullptr;
    ScriptUi* script_ui_ = nullptr;
    EditHistory* history_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    QMenu* renderer_menu_ = nullptr;
    QMenu* draw_mode_menu_ = nullptr;
    QMenu* post_menu_ = nullptr;
    QMenu* projection_menu_ = nullptr;
    QMenu* stereo_menu_ = nullptr;
    bool had_objects_ = false;
};

}  // namespace ofapp
