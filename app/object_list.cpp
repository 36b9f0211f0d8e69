#include "object_list.h"

#include <QHeaderView>
#include <QKeyEvent>
#include <QMenu>
#include <QSignalBlocker>
#include <QSlider>
#include <cmath>
#include <map>
#include <sstream>

#include "openflipper/core/logger.h"
#include "python_env.h"

namespace ofapp {

namespace {
constexpr int kRoleId = Qt::UserRole;
}

ObjectList::ObjectList(of::Scene& scene, py::object py_scene, QWidget* parent)
    : QTreeWidget(parent), scene_(scene), py_scene_(std::move(py_scene)) {
    setColumnCount(6);
    setHeaderLabels({"Object", "Type", "Vis", "Tgt", "Src", "Opacity"});
    headerItem()->setToolTip(kVisible, "visible");
    headerItem()->setToolTip(kTarget, "target: selections and algorithms act on it");
    headerItem()->setToolTip(kSource, "source: the input of two-object algorithms");
    headerItem()->setToolTip(kOpacity, "opacity: below 100% the object is translucent");
    header()->setStretchLastSection(false);
    header()->setSectionResizeMode(kName, QHeaderView::Stretch);
    header()->setSectionResizeMode(kType, QHeaderView::ResizeToContents);
    for (int c = kVisible; c <= kSource; ++c) header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    header()->setSectionResizeMode(kOpacity, QHeaderView::Fixed);
    header()->resizeSection(kOpacity, 90);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setContextMenuPolicy(Qt::CustomContextMenu);
    setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    connect(this, &QTreeWidget::itemChanged, this, &ObjectList::on_item_changed);
    connect(this, &QWidget::customContextMenuRequested, this, &ObjectList::context_menu);
    refresh(true);
}

ObjectList::~ObjectList() {
    py::gil_scoped_acquire gil;
    py_scene_ = py::object();
}

std::string ObjectList::signature() const {
    std::ostringstream s;
    for (of::ObjectId id : scene_.ids()) {
        if (!scene_.contains(id)) continue;
        const of::DataObject& o = scene_.object(id);
        s << id << ':' << o.name() << ':' << o.type_name() << ':' << o.parent() << ':' << o.visible() << o.target() << o.source() << ';';
    }
    return s.str();
}

void ObjectList::refresh(bool force) {
    std::string sig = signature();
    if (!force && sig == shown_) return;
    shown_ = sig;
    std::vector<int> keep = selected_ids();
    filling_ = true;
    clear();
    std::map<int, QTreeWidgetItem*> items;
    auto ids = scene_.ids();
    for (of::ObjectId id : ids) {  // ids grow, but a group may come after its children: two passes
        const of::DataObject& o = scene_.object(id);
        auto* item = new QTreeWidgetItem;
        item->setData(kName, kRoleId, id);
        item->setText(kName, QString::fromStdString(o.name()));
        item->setText(kType, QString::fromStdString(o.type_name()));
        item->setToolTip(kName, QString("%1, id %2\n%3").arg(QString::fromStdString(o.type_name())).arg(id).arg(QString::fromStdString(o.source_path())));
        item->setFlags(item->flags() | Qt::ItemIsEditable);
        item->setCheckState(kVisible, o.visible() ? Qt::Checked : Qt::Unchecked);
        item->setCheckState(kTarget, o.target() ? Qt::Checked : Qt::Unchecked);
        item->setCheckState(kSource, o.source() ? Qt::Checked : Qt::Unchecked);
        items[id] = item;
    }
    for (of::ObjectId id : ids) {
        of::ObjectId parent = scene_.object(id).parent();
        if (parent != of::kNoObject && items.count(parent)) items[parent]->addChild(items[id]);
        else addTopLevelItem(items[id]);
    }
    for (of::ObjectId id : ids) {  // in the tree now: a widget per row
        const of::DataObject& o = scene_.object(id);
        if (o.type_name() == "Group") continue;  // a group has no opacity of its own
        auto* slider = new QSlider(Qt::Horizontal);
        slider->setRange(0, 100);
        slider->setValue(int(std::lround(o.appearance().opacity * 100)));
        slider->setTracking(false);  // one recorded change when the handle is let go, not one per pixel of a drag
        slider->setToolTip("opacity of " + QString::fromStdString(o.name()));
        connect(slider, &QSlider::valueChanged, this, [this, id](int v) { set_opacity(id, v / 100.0); });
        setItemWidget(items[id], kOpacity, slider);
    }
    expandAll();
    for (int id : keep)
        if (items.count(id)) items[id]->setSelected(true);
    filling_ = false;
}

std::vector<int> ObjectList::selected_ids() const {
    std::vector<int> out;
    for (auto* item : selectedItems()) out.push_back(item->data(kName, kRoleId).toInt());
    return out;
}

QTreeWidgetItem* ObjectList::item_of(int id) const {
    QTreeWidgetItemIterator it(const_cast<ObjectList*>(this));
    for (; *it; ++it)
        // cppcheck-suppress identicalInnerCondition ; *it is the current item, the loop test only checks it exists
        if ((*it)->data(kName, kRoleId).toInt() == id) return *it;
    return nullptr;
}

// Both run from itemChanged: the rebuild waits until the item's own signal has returned.
void ObjectList::rename(int id, const QString& name) {
    with_python("rename", [&] { py_scene_.attr("object")(id).attr("name") = name.toStdString(); });
    QMetaObject::invokeMethod(this, [this] { refresh(); }, Qt::QueuedConnection);
}

void ObjectList::set_flag(int id, Column column, bool on) {
    const char* attr = column == kVisible ? "visible" : column == kTarget ? "target" : "source";
    with_python(std::string("set ") + attr, [&] { py_scene_.attr("object")(id).attr(attr) = on; });
    QMetaObject::invokeMethod(this, [this] {
        refresh();
        Q_EMIT changed_by_user();
    }, Qt::QueuedConnection);
}

void ObjectList::set_opacity(int id, double opacity) {
    with_python("set opacity", [&] { py_scene_.attr("object")(id).attr("opacity") = opacity; });
    Q_EMIT changed_by_user();
}

QSlider* ObjectList::opacity_slider(int id) const {
    QTreeWidgetItem* item = item_of(id);
    return item ? qobject_cast<QSlider*>(itemWidget(item, kOpacity)) : nullptr;
}

void ObjectList::object_updated(int id) {
    QSlider* s = scene_.contains(id) ? opacity_slider(id) : nullptr;
    if (!s || s->isSliderDown()) return;
    QSignalBlocker quiet(s);  // showing the value is no new change
    s->setValue(int(std::lround(scene_.object(id).appearance().opacity * 100)));
}

void ObjectList::remove_selected() {
    if (busy_ && busy_()) {
        of::log().warning("app", "objects cannot be deleted while a job runs (it may be using them)");
        return;
    }
    for (int id : selected_ids())
        with_python("delete", [&] {
            if (scene_.contains(id)) py_scene_.attr("remove")(py_scene_.attr("object")(id));
        });
    refresh();
    Q_EMIT changed_by_user();
}

void ObjectList::group_selected(const QString& name) {
    auto ids = selected_ids();
    if (ids.empty()) return;
    with_python("group", [&] {
        py::object g = py_scene_.attr("add_group")(name.toStdString());
        for (int id : ids) py_scene_.attr("set_parent")(py_scene_.attr("object")(id), g);
    });
    refresh();
}

void ObjectList::ungroup_selected() {
    for (int id : selected_ids())
        with_python("ungroup", [&] {
            if (scene_.object(id).parent() != of::kNoObject) py_scene_.attr("set_parent")(py_scene_.attr("object")(id), py::none());
        });
    refresh();
}

void ObjectList::on_item_changed(QTreeWidgetItem* item, int column) {
    if (filling_) return;
    int id = item->data(kName, kRoleId).toInt();
    if (!scene_.contains(id)) return;
    if (column == kName) {
        if (item->text(kName).toStdString() != scene_.object(id).name()) rename(id, item->text(kName));
    } else if (column >= kVisible) {
        set_flag(id, Column(column), item->checkState(column) == Qt::Checked);
    }
}

void ObjectList::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Delete) return remove_selected();
    QTreeWidget::keyPressEvent(e);
}

bool ObjectList::edit(const QModelIndex& index, EditTrigger trigger, QEvent* event) {
    return index.column() == kName && QTreeWidget::edit(index, trigger, event);
}

void ObjectList::context_menu(const QPoint& pos) {
    QTreeWidgetItem* item = itemAt(pos);
    QMenu menu;
    if (item) {
        int id = item->data(kName, kRoleId).toInt();
        menu.addAction("Rename", [this, item] { editItem(item, kName); });
        menu.addAction("Save", [this, id] { Q_EMIT save_requested(id); });
        menu.addAction("Save as...", [this, id] { Q_EMIT save_as_requested(id); });
        menu.addSeparator();
    }
    menu.addAction("Group selected", [this] { group_selected(); });
    menu.addAction("Ungroup selected", [this] { ungroup_selected(); });
    menu.addSeparator();
    menu.addAction("Delete selected", [this] { remove_selected(); });
    menu.exec(viewport()->mapToGlobal(pos));
}

}  // namespace ofapp
