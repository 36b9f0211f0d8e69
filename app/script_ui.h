#pragma once
// ScriptUi: the user interface scripts and Python plug-ins add at run time
// (panels from Designer .ui files or openflipper.ui forms as docks,
// toolbox tabs or dialogs; menu and toolbar actions). Each addition has an
// id and an owner (the plug-in whose init_ui made it, "" for scripts), so
// it can be removed alone or with everything its plug-in made when that
// plug-in is reloaded or unloaded. Removal happens on the next turn of the
// event loop: a button may remove its own panel.
#include <QKeySequence>
#include <QObject>
#include <QPointer>
#include <QString>
#include <pybind11/pybind11.h>
#include <vector>

class QMainWindow;
class QMenu;
class QToolBar;
class QWidget;

namespace ofapp {

namespace py = pybind11;

class ScriptUi : public QObject {
    Q_OBJECT
public:
    enum class Kind { Dock, Toolbox, Dialog, Action };
    struct Entry {
        int id;
        Kind kind;
        QString title;             // panel title, or the action's menu path
        QString owner;             // plug-in name, "" for scripts
        QPointer<QObject> object;  // the dock, dialog or action
        QPointer<QWidget> content; // a panel's widgets
    };

    explicit ScriptUi(QMainWindow& window);

    // Shows content as a dock (area "left", "right", "top", "bottom"), a tab beside the Toolboxes or a dialog.
    int add_panel(QWidget* content, const QString& title, Kind kind, const QString& area, const QString& owner);
    // path "Menu/Submenu/Action": menus made as needed; toolbar: also on the Scripts toolbar. fn(): what it runs.
    int add_action(const QString& path, const QString& shortcut, bool toolbar, py::object fn, const QString& owner);
    QWidget* content(int id) const;  // a panel's widgets; throws py::value_error once removed
    QObject* object(int id) const;   // the dock, dialog or action; throws likewise
    bool exists(int id) const;
    void remove(int id);
    int remove_owner(const QString& owner);  // how many went
    const std::vector<Entry>& entries() const { return entries_; }
    static const char* kind_name(Kind k);

private:
    const Entry& entry(int id) const;
    QMenu* menu_for(const QStringList& titles);  // finds or makes the menus

    QMainWindow& window_;
    std::vector<Entry> entries_;
    std::vector<QPointer<QMenu>> made_menus_;  // removed once their last script action goes
    QToolBar* toolbar_ = nullptr;
    int next_id_ = 1;
};

}  // namespace ofapp
