#include "selection_toolbar.h"

#include <QActionGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <algorithm>
#include <cmath>

#include "openflipper/selection/selector.h"
#include "selection_tool.h"

namespace ofapp {

namespace {
// Shown order; custom primitives and metaphors of later selectors follow.
const std::vector<std::string> kPrimitiveOrder = {"vertex", "edge", "halfedge", "face"};
const std::vector<std::string> kMetaphorOrder = {"toggle", "surface_lasso", "volume_lasso", "sphere", "flood_fill", "boundary", "component"};

template <class Set>
std::vector<std::string> ordered(const Set& items, const std::vector<std::string>& order) {
    std::vector<std::string> out;
    for (auto& o : order)
        if (items.count(o)) out.push_back(o);
    for (auto& i : items)
        if (std::find(order.begin(), order.end(), i) == order.end()) out.push_back(i);
    return out;
}
QString label(const std::string& s) { return QString::fromStdString(s).replace('_', ' '); }
}  // namespace

SelectionToolbar::SelectionToolbar(of::Scene& scene, SelectionTool& tool, Operation op, QWidget* parent)
    : QToolBar("Selection", parent), scene_(scene), tool_(tool), op_(std::move(op)) {
    setObjectName("selection_toolbar");
    navigate_ = addAction("navigate");
    navigate_->setCheckable(true);
    navigate_->setChecked(true);
    navigate_->setToolTip("Mouse navigates the view (Esc)");
    navigate_->setShortcut(Qt::Key_Escape);
    connect(navigate_, &QAction::triggered, this, [this] {
        if (auto* a = meta_group_->checkedAction()) a->setChecked(false);
        navigate_->setChecked(true);
        tool_.set_tool(tool_.primitive(), QString());
    });
    prim_group_ = new QActionGroup(this);
    meta_group_ = new QActionGroup(this);
    meta_group_->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
    addSeparator();
    prim_anchor_ = addSeparator();  // primitives go before it, metaphors before meta_anchor_
    meta_anchor_ = addSeparator();
    mode_ = new QComboBox(this);
    mode_->addItems({"select", "deselect", "toggle"});
    mode_->setToolTip("What the metaphor does to what it chooses (Ctrl while clicking: deselect)");
    addWidget(mode_);
    addWidget(new QLabel(" radius ", this));
    radius_ = new QDoubleSpinBox(this);
    radius_->setDecimals(4);
    radius_->setRange(1e-6, 1e6);
    radius_->setValue(tool_.radius());
    radius_->setToolTip("Sphere radius in object units (mouse wheel while the sphere is active)");
    addWidget(radius_);
    addWidget(new QLabel(" angle ", this));
    angle_ = new QDoubleSpinBox(this);
    angle_->setRange(0, 180);
    angle_->setValue(tool_.max_angle());
    angle_->setSuffix(QString::fromUtf8("\u00b0"));
    angle_->setToolTip("Flood fill: largest angle between neighbouring face normals");
    addWidget(angle_);
    addSeparator();
    for (const char* name : {"all", "none", "invert"}) {
        QAction* a = addAction(name);
        a->setToolTip(QString("Selection: %1 on the target objects (current primitive)").arg(name));
        connect(a, &QAction::triggered, this, [this, name] { op_(name, tool_.primitive()); });
    }
    connect(mode_, &QComboBox::currentTextChanged, &tool_, &SelectionTool::set_mode);
    connect(radius_, &QDoubleSpinBox::valueChanged, &tool_, &SelectionTool::set_radius);
    connect(angle_, &QDoubleSpinBox::valueChanged, &tool_, &SelectionTool::set_max_angle);
    connect(&tool_, &SelectionTool::changed, this, [this] {
        if (std::abs(radius_->value() - tool_.radius()) > 1e-12) {
            QSignalBlocker b(radius_);
            radius_->setValue(tool_.radius());
        }
    });
    rebuild();
}

std::map<std::string, std::set<std::string>> SelectionToolbar::offered() const {
    std::map<std::string, std::set<std::string>> out;
    auto& reg = of::sel::SelectorRegistry::instance();
    for (of::ObjectId id : scene_.ids()) {
        const of::DataObject& o = scene_.object(id);
        if (!o.target() || !reg.has(o.type_name())) continue;
        auto s = reg.get(o.type_name());
        for (auto& p : s->primitives())
            for (auto& m : s->metaphors(p)) out[p].insert(m);
    }
    return out;
}

void SelectionToolbar::rebuild() {
    auto offer = offered();
    std::string sig;
    for (auto& [p, ms] : offer) {
        sig += p + ":";
        for (auto& m : ms) sig += m + ",";
    }
    if (sig == signature_ && !prim_group_->actions().isEmpty()) return;
    signature_ = sig;
    for (QAction* a : prim_group_->actions()) {
        prim_group_->removeAction(a);
        delete a;
    }
    std::set<std::string> prims;
    for (auto& [p, ms] : offer) prims.insert(p);
    QString keep = tool_.primitive();
    for (const std::string& p : ordered(prims, kPrimitiveOrder)) {
        auto* a = new QAction(label(p), prim_group_);
        a->setCheckable(true);
        a->setData(QString::fromStdString(p));
        a->setToolTip("select " + label(p) + " primitives");
        insertAction(prim_anchor_, a);
        connect(a, &QAction::triggered, this, [this, p] {
            tool_.set_tool(QString::fromStdString(p), tool_.metaphor());
            rebuild_metaphors();
        });
    }
    QAction* pick = nullptr;
    for (QAction* a : prim_group_->actions())
        if (a->data().toString() == keep || (!pick && a->data().toString() == "face")) pick = a;
    if (!pick && !prim_group_->actions().isEmpty()) pick = prim_group_->actions().front();
    if (pick) {
        pick->setChecked(true);
        tool_.set_tool(pick->data().toString(), tool_.metaphor());
    }
    rebuild_metaphors();
}

void SelectionToolbar::rebuild_metaphors() {
    QString keep = tool_.metaphor();
    for (QAction* a : meta_group_->actions()) {
        meta_group_->removeAction(a);
        delete a;
    }
    auto offer = offered();
    auto it = offer.find(tool_.primitive().toStdString());
    bool kept = false;
    if (it != offer.end()) {
        for (const std::string& m : ordered(it->second, kMetaphorOrder)) {
            auto* a = new QAction(label(m), meta_group_);
            a->setCheckable(true);
            a->setData(QString::fromStdString(m));
            a->setToolTip(label(m) + " selection of " + tool_.primitive() + " primitives");
            insertAction(meta_anchor_, a);
            connect(a, &QAction::triggered, this, [this, m](bool on) {
                navigate_->setChecked(!on);
                tool_.set_tool(tool_.primitive(), on ? QString::fromStdString(m) : QString());
            });
            if (a->data().toString() == keep) {
                a->setChecked(true);
                kept = true;
            }
        }
    }
    if (!kept && !keep.isEmpty()) {
        tool_.set_tool(tool_.primitive(), QString());
        navigate_->setChecked(true);
    }
}

bool SelectionToolbar::choose(const QString& primitive, const QString& metaphor) {
    for (QAction* a : prim_group_->actions())
        if (a->data().toString() == primitive) {
            if (!a->isChecked()) a->trigger();
            for (QAction* m : meta_group_->actions())
                if (m->data().toString() == metaphor) {
                    if (!m->isChecked()) m->trigger();
                    return true;
                }
            return metaphor.isEmpty() ? (navigate_->trigger(), true) : false;
        }
    return false;
}

void SelectionToolbar::set_mode(const QString& mode) { mode_->setCurrentText(mode); }

QStringList SelectionToolbar::primitives() const {
    QStringList out;
    for (QAction* a : prim_group_->actions()) out << a->data().toString();
    return out;
}

QStringList SelectionToolbar::metaphors() const {
    QStringList out;
    for (QAction* a : meta_group_->actions()) out << a->data().toString();
    return out;
}

}  // namespace ofapp
