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
    if (sync(op == "redo") && op != "redo" && op != "undo") undone_.clear();
    update_actions();
}

bool EditHistory::sync(bool redo_op) {
    bool made = false;
    auto erase_latest = [](std::vector<int>& order, int id) {
        auto last = std::find(order.rbegin(), order.rend(), id);
        if (last != order.rend()) order.erase(std::next(last).base());
    };
    for (of::ObjectId id : scene_.ids()) {
        const size_t undo_now = scene_.backups().undo_count(id), redo_now = scene_.backups().redo_count(id);
        const size_t undo_before = undo_counts_[id], redo_before = redo_counts_[id];
        if (undo_now < undo_before) {
            // Undone, by the menu, the console or a script: the steps the redo history gained can come back
            // (the rest went over the undo limits).
            const size_t undone = std::min(undo_before - undo_now, redo_now > redo_before ? redo_now - redo_before : 0);
            for (size_t k = undo_now; k < undo_before; ++k) erase_latest(done_, id);
            for (size_t k = 0; k < undone; ++k) undone_.push_back(id);
        } else if (undo_now > undo_before) {
            // A redo takes its step off the redo history; a new change clears it (the counts alone cannot tell
            // a redo of the last undone step from a new change after it: the command's op does).
            const size_t redone = redo_op && redo_before > redo_now ? std::min(redo_before - redo_now, undo_now - undo_before) : 0;
            for (size_t k = 0; k < redone; ++k) erase_latest(undone_, id);
            for (size_t k = undo_before; k < undo_now; ++k) done_.push_back(id);
            if (undo_now - undo_before > redone) made = true;
        }
        undo_counts_[id] = undo_now;
        redo_counts_[id] = redo_now;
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
    sync(false);  // before the command's event: it then finds nothing new
    update_actions();
    return ok;
}

bool EditHistory::redo() {
    int id = next_redo();
    if (id == of::kNoObject) return false;
    bool ok = with_python("redo", [&] { py_scene_.attr("redo")(py_scene_.attr("object")(id)); });
    sync(true);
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
