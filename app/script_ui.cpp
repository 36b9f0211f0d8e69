#include "script_ui.h"

#include <QAction>
#include <QDialog>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "openflipper/core/logger.h"
#include "py_callback.h"

namespace ofapp {

namespace {

QString plain(QString title) { return title.remove('&').trimmed(); }

Qt::DockWidgetArea parse_area(const QString& a) {
    if (a == "left") return Qt::LeftDockWidgetArea;
    if (a == "right") return Qt::RightDockWidgetArea;
    if (a == "top") return Qt::TopDockWidgetArea;
    if (a == "bottom") return Qt::BottomDockWidgetArea;
    throw py::value_error("dock must be 'left', 'right', 'top' or 'bottom', got '" + a.toStdString() + "'");
}

std::string describe(const ScriptUi::Entry& e) {
    return std::string(ScriptUi::kind_name(e.kind)) + " '" + e.title.toStdString() + "'" +
           (e.owner.isEmpty() ? std::string() : " of plug-in " + e.owner.toStdString());
}

}  // namespace

ScriptUi::ScriptUi(QMainWindow& window) : QObject(&window), window_(window) {}

const char* ScriptUi::kind_name(Kind k) {
    switch (k) {
        case Kind::Dock: return "dock";
        case Kind::Toolbox: return "toolbox";
        case Kind::Dialog: return "dialog";
        case Kind::Action: return "action";
    }
    return "?";
}

int ScriptUi::add_panel(QWidget* content, const QString& title, Kind kind, const QString& area, const QString& owner) {
    Entry e{next_id_++, kind, title, owner, nullptr, content};
    if (kind == Kind::Dialog) {
        auto* d = new QDialog(&window_);
        d->setWindowTitle(title);
        d->setObjectName("script:" + title);
        auto* lay = new QVBoxLayout(d);
        lay->addWidget(content);
        d->show();
        e.object = d;
    } else {
        auto* d = new QDockWidget(title, &window_);
        d->setObjectName("script:" + title);
        d->setWidget(content);
        if (kind == Kind::Toolbox) {
            auto* tools = window_.findChild<QDockWidget*>("Toolboxes");
            window_.addDockWidget(tools ? window_.dockWidgetArea(tools) : Qt::RightDockWidgetArea, d);
            if (tools) window_.tabifyDockWidget(tools, d);
        } else {
            window_.addDockWidget(parse_area(area), d);
        }
        d->show();
        d->raise();
        e.object = d;
    }
    entries_.push_back(e);
    of::log().info("ui", "added " + describe(e));
    return e.id;
}

QMenu* ScriptUi::menu_for(const QStringList& titles) {
    QMenu* menu = nullptr;
    for (const QString& t : titles) {
        QList<QAction*> actions = menu ? menu->actions() : window_.menuBar()->actions();
        QMenu* found = nullptr;
        for (QAction* a : actions)
            if (a->menu() && plain(a->text()) == t) found = a->menu();
        if (!found) {
            found = menu ? menu->addMenu(t) : window_.menuBar()->addMenu(t);
            made_menus_.push_back(found);
        }
        menu = found;
    }
    return menu;
}

int ScriptUi::add_action(const QString& path, const QString& shortcut, bool toolbar, py::object fn, const QString& owner) {
    QStringList parts = path.split('/');
    for (const QString& p : parts)
        if (p.trimmed().isEmpty()) throw py::value_error("menu path '" + path.toStdString() + "' has an empty part");
    if (!toolbar && parts.size() < 2)
        throw py::value_error("menu path '" + path.toStdString() + "' needs a menu and an action ('Tools/Smooth'), or toolbar=True");
    QKeySequence keys(shortcut);
    if (!shortcut.isEmpty() && keys.isEmpty()) throw py::value_error("unknown shortcut '" + shortcut.toStdString() + "'");
    if (!py::isinstance<py::function>(fn) && !py::hasattr(fn, "__call__"))
        throw py::type_error("the action '" + path.toStdString() + "' needs a callable");

    Entry e{next_id_++, Kind::Action, path, owner, nullptr, nullptr};
    auto* action = new QAction(parts.last(), &window_);
    action->setObjectName("script:" + path);
    action->setShortcut(keys);
    auto* cb = new PyCallback(std::move(fn), "action " + path, action);
    connect(action, &QAction::triggered, cb, [cb] { cb->call(); });
    if (parts.size() > 1) menu_for(parts.mid(0, parts.size() - 1))->addAction(action);
    else window_.addAction(action);  // the shortcut works without a menu
    if (toolbar) {
        if (!toolbar_) {
            toolbar_ = new QToolBar("Scripts", &window_);
            toolbar_->setObjectName("Scripts");
            window_.addToolBar(Qt::TopToolBarArea, toolbar_);
        }
        toolbar_->addAction(action);
        toolbar_->show();
    }
    e.object = action;
    entries_.push_back(e);
    of::log().info("ui", "added " + describe(e));
    return e.id;
}

const ScriptUi::Entry& ScriptUi::entry(int id) const {
    for (auto& e : entries_)
        if (e.id == id) return e;
    throw py::value_error("this script UI element (id " + std::to_string(id) + ") was removed");
}

bool ScriptUi::exists(int id) const {
    for (auto& e : entries_)
        if (e.id == id) return true;
    return false;
}

QWidget* ScriptUi::content(int id) const {
    const Entry& e = entry(id);
    if (!e.content) throw py::value_error(describe(e) + " has no widgets (gone with its window)");
    return e.content;
}

QObject* ScriptUi::object(int id) const {
    const Entry& e = entry(id);
    if (!e.object) throw py::value_error(describe(e) + " is gone");
    return e.object;
}

void ScriptUi::remove(int id) {
    auto it = std::find_if(entries_.begin(), entries_.end(), [id](const Entry& e) { return e.id == id; });
    if (it == entries_.end()) throw py::value_error("this script UI element (id " + std::to_string(id) + ") was removed already");
    Entry e = *it;
    entries_.erase(it);
    if (auto* dock = qobject_cast<QDockWidget*>(e.object.data())) {
        window_.removeDockWidget(dock);
        dock->deleteLater();
    } else if (auto* dialog = qobject_cast<QDialog*>(e.object.data())) {
        dialog->hide();
        dialog->deleteLater();
    } else if (auto* action = qobject_cast<QAction*>(e.object.data())) {
        for (QObject* o : action->associatedObjects())
            if (auto* w = qobject_cast<QWidget*>(o)) w->removeAction(action);
        action->deleteLater();
        for (auto m = made_menus_.rbegin(); m != made_menus_.rend(); ++m)  // submenus come after their parents
            if (*m && (*m)->actions().isEmpty()) {  // a menu made for script actions, now empty
                for (QObject* o : (*m)->menuAction()->associatedObjects())
                    if (auto* w = qobject_cast<QWidget*>(o)) w->removeAction((*m)->menuAction());
                (*m)->deleteLater();
            }
        if (toolbar_ && toolbar_->actions().isEmpty()) toolbar_->hide();
    }
    of::log().info("ui", "removed " + describe(e));
}

int ScriptUi::remove_owner(const QString& owner) {
    std::vector<int> ids;
    for (auto& e : entries_)
        if (e.owner == owner) ids.push_back(e.id);
    for (int id : ids) remove(id);
    return int(ids.size());
}

}  // namespace ofapp
