#pragma once
// ParamWidget: the input for one function parameter, chosen by its type:
// int -> spin box, float -> double spin box (ranges from the spec), bool ->
// check box, str -> combo box (choices) or line edit, object -> combo box
// of the scene's objects of the required type, lists / dicts -> line edit
// ("1, 2, 3" / "a=1, b=2"). Optional parameters without a default get a
// check box: unchecked means "not given".
#include <QWidget>
#include <optional>

#include "openflipper/core/function_registry.h"
#include "openflipper/core/scene.h"

class QCheckBox;

namespace ofapp {

class ParamWidget : public QWidget {
    Q_OBJECT
public:
    ParamWidget(const of::ParamSpec& spec, of::Scene& scene, QWidget* parent = nullptr);

    const of::ParamSpec& spec() const { return spec_; }
    // The value to pass, nullopt when not given; throws of::InvalidInput for unparsable text.
    std::optional<of::Value> value() const;
    // Sets the input from text as a user would type it (tests, restoring); throws InvalidInput.
    void set_text(const QString& text);
    QString text() const;
    void refresh_objects();  // the scene's objects changed
    QWidget* input() const { return input_; }
    bool optional_unset() const;  // an optional parameter whose box is unchecked

private:
    of::ParamSpec spec_;
    of::Scene& scene_;
    QWidget* input_ = nullptr;
    QCheckBox* given_ = nullptr;  // optional parameters only
};

}  // namespace ofapp
