#pragma once
// EditHistory: the Edit menu's Undo and Redo over the whole scene. The
// core keeps undo steps per object (BackupStore); this keeps the order in
// which objects changed, so Undo reverts the latest change of any object
// and Redo re-applies what Undo reverted, newest first. Both go through
// the Python Scene (scene.undo / scene.redo), so they are recorded. The
// order follows the recorder's commands: a step made, undone or redone
// from the console or a script is followed too (Redo re-applies an undo
// typed in the console).
#include <QObject>
#include <QString>
#include <map>
#include <pybind11/pybind11.h>
#include <vector>

#include "openflipper/core/scene.h"

class QAction;

namespace ofapp {

namespace py = pybind11;

class EditHistory : public QObject {
    Q_OBJECT
public:
    EditHistory(of::Scene& scene, py::object py_scene, QObject* parent = nullptr);
    ~EditHistory() override;
    // Makes the menu's actions (standard Undo / Redo shortcuts); they follow what can be done.
    void set_actions(QAction* undo, QAction* redo);
    bool undo();  // false when there is nothing to undo (or it failed: logged)
    bool redo();
    QString undo_label() const;  // "smoother.smooth on bunny", or "" when nothing can be undone
    QString redo_label() const;
    void command_recorded(qulonglong seq);  // from SceneEvents
    void refresh();                          // the actions' texts and states

private:
    int next_undo() const;  // object id, or kNoObject
    int next_redo() const;
    void update_actions();
    // Follows the objects' undo and redo counts, whatever made them change (the menu, the console, a
    // script); redo_op: the change was a redo. True if a new step was made.
    bool sync(bool redo_op);

    of::Scene& scene_;
    py::object py_scene_;
    std::map<int, size_t> undo_counts_, redo_counts_;
    std::vector<int> done_;    // objects in the order of their changes (one entry per step)
    std::vector<int> undone_;  // objects Undo reverted, newest last
    QAction* undo_action_ = nullptr;
    QAction* redo_action_ = nullptr;
};

}  // namespace ofapp
