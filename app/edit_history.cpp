#include "edit_history.h"

#include <QAction>
#include <algorithm>

#include "openflipper/core/backup.h"
#include "python_env.h"

namespace ofapp {

EditHistory::EditHistory(of::Scene& scene, py::object py_scene, QObject* parent)
    : QObject(parent), scene_(scene), py_scene_(std::move(py_scene)) {}

EditHistory::~EditHistory() {
    py::gil_scoped_acquire gil;  // the window goes down after its own destructor let the GIL go
    py_scene_ = py::object();
}

void EditHistory::set_actions(QAction* undo, QAction* redo) {
    undo_action_ = undo;
    redo_action_ = redo;
    refresh();
}

void EditHistory::command_recorded(qulonglong seq) {
    std::string op;
    const auto commands = scene_.recorder().commands();
    for (auto it = commands.rbegin(); it != commands.rend(); ++it)
        if ((*it)->seq == seq) {
            op = (*it)->op;
            break;
        }
    // A new change (not an undo or redo) means what was undone cannot come back.
    if (sync() && op != "redo" && op != "undo") undone_.clear();
    update_actions();
}

bool EditHistory::sync() {
    bool made = false;
    for (of::ObjectId id : scene_.ids()) {
        size_t now = scene_.backups().undo_count(id), before = undo_counts_[id];
        for (size_t k = before; k < now; ++k) done_.push_back(id), made = true;
        for (size_t k = now; k < before; ++k) {  // undone: its latest step leaves the order
            auto last = std::find(done_.rbegin(), done_.rend(), id);
            if (last != done_.rend()) done_.erase(std::next(last).base());
        }
        undo_counts_[id] = now;
    }
    return made;
}

void EditHistory::refresh() { update_actions(); }

int EditHistory::next_undo() const {
    for (auto it = done_.rbegin(); it != done_.rend(); ++it)
        if (scene_.contains(*it) && scene_.backups().undo_count(*it) > 0) return *it;
    return of::kNoObject;
}

int EditHistory::next_redo() const {
    for (auto it = undone_.rbegin(); it != undone_.rend(); ++it)
        if (scene_.contains(*it) && scene_.backups().redo_count(*it) > 0) return *it;
    return of::kNoObject;
}

bool EditHistory::undo() {
    int id = next_undo();
    if (id == of::kNoObject) return false;
    bool ok = with_python("undo", [&] { py_scene_.attr("undo")(py_scene_.attr("object")(id)); });
    if (ok) undone_.push_back(id);
    sync();  // before the command's event: it then finds nothing new
    update_actions();
    return ok;
}

bool EditHistory::redo() {
    int id = next_redo();
    if (id == of::kNoObject) return false;
    auto last = std::find(undone_.rbegin(), undone_.rend(), id);
    undone_.erase(std::next(last).base());
    bool ok = with_python("redo", [&] { py_scene_.attr("redo")(py_scene_.attr("object")(id)); });
    sync();
    update_actions();
    return ok;
}

QString EditHistory::undo_label() const {
    int id = next_undo();
    if (id == of::kNoObject) return QString();
    return QString::fromStdString(scene_.backups().undo_description(id) + " on " + scene_.object(id).name());
}

QString EditHistory::redo_label() const {
    int id = next_redo();
    return id == of::kNoObject ? QString() : QString::fromStdString(scene_.object(id).name());
}

void EditHistory::update_actions() {
    if (!undo_action_) return;
    QString u = undo_label(), r = redo_label();
    undo_action_->setEnabled(!u.isEmpty());
    undo_action_->setText(u.isEmpty() ? "&Undo" : "&Undo (" + u + ")");  // menus name actions without the "(...)"
    redo_action_->setEnabled(!r.isEmpty());
    redo_action_->setText(r.isEmpty() ? "&Redo" : "&Redo (" + r + ")");
}

}  // namespace ofapp
