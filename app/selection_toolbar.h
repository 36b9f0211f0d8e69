#pragma once
// SelectionToolbar: what the selection base layer offers for the target
// objects, as buttons. The primitive types come from the type selectors
// registered for the targets' types, the metaphors from what the chosen
// primitive supports on them; a "navigate" button leaves selection mode.
// Mode (select / deselect / toggle), the sphere radius and the flood-fill
// angle complete a request; all / none / invert act on the targets.
#include <QToolBar>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "openflipper/core/scene.h"

class QActionGroup;
class QComboBox;
class QDoubleSpinBox;

namespace ofapp {

class SelectionTool;

class SelectionToolbar : public QToolBar {
    Q_OBJECT
public:
    // operation(name, primitive): runs select_all / clear_selection / invert_selection on the targets.
    using Operation = std::function<void(const QString& op, const QString& primitive)>;
    SelectionToolbar(of::Scene& scene, SelectionTool& tool, Operation op, QWidget* parent = nullptr);

    void rebuild();  // the targets or their types changed
    // Chooses a tool as clicking its buttons would; false when not offered for the targets.
    bool choose(const QString& primitive, const QString& metaphor);
    void set_mode(const QString& mode);
    QStringList primitives() const;
    QStringList metaphors() const;  // for the current primitive

private:
    void rebuild_metaphors();
    std::map<std::string, std::set<std::string>> offered() const;  // primitive -> metaphors over the targets

    of::Scene& scene_;
    SelectionTool& tool_;
    Operation op_;
    QActionGroup* prim_group_ = nullptr;
    QActionGroup* meta_group_ = nullptr;
    QAction* navigate_ = nullptr;
    QAction* prim_anchor_ = nullptr;  // separator after the primitive buttons
    QAction* meta_anchor_ = nullptr;  // separator after the metaphor buttons
    QComboBox* mode_ = nullptr;
    QDoubleSpinBox* radius_ = nullptr;
    QDoubleSpinBox* angle_ = nullptr;
    std::string signature_;
};

}  // namespace ofapp
