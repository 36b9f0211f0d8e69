#pragma once
// ObjectList: the scene's objects as a tree (groups hold their children)
// with their type names (any registered type, C++ or Python), check boxes
// for visible / target / source, an opacity slider per object (its
// transparency; translucent objects blend under every renderer, exactly
// under dual_depth_peeling), inline rename, delete, group and ungroup.
// Every change goes through the Python Scene API, so it lands in the script
// log exactly as a script would have done it.
#include <QTreeWidget>

class QSlider;
#include <functional>
#include <pybind11/pybind11.h>
#include <string>

#include "openflipper/core/scene.h"

namespace ofapp {

namespace py = pybind11;

class ObjectList : public QTreeWidget {
    Q_OBJECT
public:
    enum Column { kName, kType, kVisible, kTarget, kSource, kOpacity };
    ObjectList(of::Scene& scene, py::object py_scene, QWidget* parent = nullptr);
    ~ObjectList() override;

    void refresh(bool force = false);  // rebuilds when the scene's structure changed
    std::vector<int> selected_ids() const;
    // While it returns true (a job may hold objects) deleting is refused.
    void set_busy_check(std::function<bool()> fn) { busy_ = std::move(fn); }
    QTreeWidgetItem* item_of(int id) const;

    // The actions (menu, keys, tests): through the Python Scene API.
    void rename(int id, const QString& name);              // the list catches up on the next event-loop turn
    void set_flag(int id, Column column, bool on);
    void set_opacity(int id, double opacity);  // 0..1, as `obj.opacity = opacity`
    QSlider* opacity_slider(int id) const;     // nullptr for a group (or an unknown id); 0..100 percent
    void object_updated(int id);               // from SceneEvents: the slider follows an opacity set elsewhere
    void remove_selected();
    void group_selected(const QString& name = "group");
    void ungroup_selected();

Q_SIGNALS:
    void save_requested(int id);
    void save_as_requested(int id);
    void changed_by_user();  // the view may need a repaint

protected:
    void keyPressEvent(QKeyEvent* e) override;
    bool edit(const QModelIndex& index, EditTrigger trigger, QEvent* event) override;  // only names are edited

private:
    std::string signature() const;
    void on_item_changed(QTreeWidgetItem* item, int column);
    void context_menu(const QPoint& pos);

    of::Scene& scene_;
    py::object py_scene_;
    std::string shown_;
    bool filling_ = false;
    std::function<bool()> busy_;
};

}  // namespace ofapp
