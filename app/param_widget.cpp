#include "param_widget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSpinBox>
#include <cmath>
#include <limits>

#include "openflipper/core/errors.h"

namespace ofapp {

namespace {

QString literal(const of::Value& v) {
    if (std::holds_alternative<std::monostate>(v)) return {};
    if (auto* s = std::get_if<std::string>(&v)) return QString::fromStdString(*s);
    if (auto* l = std::get_if<std::vector<int64_t>>(&v)) {
        QStringList out;
        for (auto i : *l) out << QString::number(i);
        return out.join(", ");
    }
    if (auto* l = std::get_if<std::vector<double>>(&v)) {
        QStringList out;
        for (auto d : *l) out << QString::number(d, 'g', 17);
        return out.join(", ");
    }
    if (auto* d = std::get_if<of::ValueDict>(&v)) {
        QStringList out;
        for (auto& [k, x] : *d) out << QString::fromStdString(k) + "=" + QString::fromStdString(of::python_literal(x));
        return out.join(", ");
    }
    return QString::fromStdString(of::python_literal(v));
}

double number(const QString& t, const std::string& what) {
    bool ok = false;
    double d = t.trimmed().toDouble(&ok);
    if (!ok) throw of::InvalidInput(what + ": '" + t.toStdString() + "' is not a number");
    return d;
}

}  // namespace

ParamWidget::ParamWidget(const of::ParamSpec& spec, of::Scene& scene, QWidget* parent) : QWidget(parent), spec_(spec), scene_(scene) {
    auto* lay = new QHBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    bool has_default = !std::holds_alternative<std::monostate>(spec.default_value);
    if (!spec.required && !has_default && spec.type != of::ValueType::Object) {
        given_ = new QCheckBox(this);
        given_->setToolTip("give this parameter");
        lay->addWidget(given_);
    }
    const double lo = spec.min.value_or(-1e9), hi = spec.max.value_or(1e9);
    switch (spec.type) {
        case of::ValueType::Int: {
            auto* w = new QSpinBox(this);
            w->setRange(int(std::max(lo, double(std::numeric_limits<int>::min()))), int(std::min(hi, double(std::numeric_limits<int>::max()))));
            if (auto* d = std::get_if<int64_t>(&spec.default_value)) w->setValue(int(*d));
            input_ = w;
            break;
        }
        case of::ValueType::Double: {
            auto* w = new QDoubleSpinBox(this);
            w->setDecimals(6);
            w->setRange(lo, hi);
            double span = hi - lo;
            w->setSingleStep(spec.min && spec.max && span > 0 ? span / 100 : 0.1);
            if (auto* d = std::get_if<double>(&spec.default_value)) w->setValue(*d);
            else if (auto* i = std::get_if<int64_t>(&spec.default_value)) w->setValue(double(*i));
            input_ = w;
            break;
        }
        case of::ValueType::Bool: {
            auto* w = new QCheckBox(this);
            if (auto* b = std::get_if<bool>(&spec.default_value)) w->setChecked(*b);
            input_ = w;
            break;
        }
        case of::ValueType::String:
            if (!spec.choices.empty()) {
                auto* w = new QComboBox(this);
                for (auto& c : spec.choices) w->addItem(QString::fromStdString(c));
                if (auto* s = std::get_if<std::string>(&spec.default_value)) w->setCurrentText(QString::fromStdString(*s));
                input_ = w;
                break;
            }
            [[fallthrough]];
        default:
            if (spec.type == of::ValueType::Object) {
                input_ = new QComboBox(this);
                refresh_objects();
            } else {
                auto* w = new QLineEdit(literal(spec.default_value), this);
                if (spec.type == of::ValueType::Dict) w->setPlaceholderText("name=value, ...");
                else if (spec.type == of::ValueType::IntList || spec.type == of::ValueType::DoubleList) w->setPlaceholderText("1, 2, 3");
                input_ = w;
            }
    }
    QString tip = QString::fromStdString(spec.doc);
    if (spec.min || spec.max)
        tip += QString("\nrange [%1, %2]").arg(spec.min ? QString::number(*spec.min) : "-inf", spec.max ? QString::number(*spec.max) : "inf");
    input_->setToolTip(tip);
    input_->setObjectName(QString::fromStdString(spec.name));
    lay->addWidget(input_, 1);
    if (given_) {
        input_->setEnabled(false);
        connect(given_, &QCheckBox::toggled, input_, &QWidget::setEnabled);
    }
}

void ParamWidget::refresh_objects() {
    auto* combo = qobject_cast<QComboBox*>(input_);
    if (spec_.type != of::ValueType::Object || !combo) return;
    int keep = combo->currentData().isValid() ? combo->currentData().toInt() : of::kNoObject;
    combo->clear();
    int pick = -1;
    for (of::ObjectId id : scene_.ids()) {
        of::DataObject& o = scene_.object(id);
        if (o.type_name() == "Group" || (!spec_.object_type.empty() && o.type_name() != spec_.object_type)) continue;
        combo->addItem(QString("%1 (%2, id %3)").arg(QString::fromStdString(o.name()), QString::fromStdString(o.type_name())).arg(id), id);
        if (id == keep || (pick < 0 && keep == of::kNoObject && o.target())) pick = combo->count() - 1;
    }
    if (pick >= 0) combo->setCurrentIndex(pick);
}

std::optional<of::Value> ParamWidget::value() const {
    if (given_ && !given_->isChecked()) return std::nullopt;
    const std::string what = spec_.name;
    switch (spec_.type) {
        case of::ValueType::Int: return of::Value(int64_t(static_cast<QSpinBox*>(input_)->value()));
        case of::ValueType::Double: return of::Value(static_cast<QDoubleSpinBox*>(input_)->value());
        case of::ValueType::Bool: return of::Value(static_cast<QCheckBox*>(input_)->isChecked());
        case of::ValueType::Object: {
            auto* combo = static_cast<QComboBox*>(input_);
            if (combo->currentIndex() < 0) {
                if (spec_.required) throw of::InvalidInput(what + ": no object of type " + (spec_.object_type.empty() ? "any" : spec_.object_type) + " in the scene");
                return std::nullopt;
            }
            return of::Value(of::ObjectRef{combo->currentData().toInt()});
        }
        default: break;
    }
    QString t = text().trimmed();
    if (spec_.type == of::ValueType::String) return of::Value(t.toStdString());
    if (t.isEmpty()) return std::nullopt;  // a required one is reported missing by the registry
    if (spec_.type == of::ValueType::IntList || spec_.type == of::ValueType::DoubleList) {
        std::vector<int64_t> ints;
        std::vector<double> doubles;
        for (const QString& part : t.remove('[').remove(']').split(',', Qt::SkipEmptyParts)) {
            double d = number(part, what);
            if (spec_.type == of::ValueType::IntList) {
                if (d != std::floor(d)) throw of::InvalidInput(what + ": '" + part.toStdString() + "' is not an integer");
                ints.push_back(int64_t(d));
            } else {
                doubles.push_back(d);
            }
        }
        return spec_.type == of::ValueType::IntList ? of::Value(ints) : of::Value(doubles);
    }
    if (spec_.type == of::ValueType::Dict) {
        of::ValueDict d;
        for (const QString& part : t.split(',', Qt::SkipEmptyParts)) {
            auto kv = part.split('=');
            if (kv.size() != 2) throw of::InvalidInput(what + ": '" + part.toStdString() + "' is not name=value");
            d[kv[0].trimmed().toStdString()] = number(kv[1], what);
        }
        return of::Value(d);
    }
    return of::Value(t.toStdString());
}

bool ParamWidget::optional_unset() const { return given_ && !given_->isChecked(); }

QString ParamWidget::text() const {
    if (auto* sb = qobject_cast<QSpinBox*>(input_)) return QString::number(sb->value());
    if (auto* ds = qobject_cast<QDoubleSpinBox*>(input_)) return QString::number(ds->value(), 'g', 17);
    if (auto* cb = qobject_cast<QCheckBox*>(input_)) return cb->isChecked() ? "true" : "false";
    if (auto* co = qobject_cast<QComboBox*>(input_)) return co->currentText();
    if (auto* le = qobject_cast<QLineEdit*>(input_)) return le->text();
    return {};
}

void ParamWidget::set_text(const QString& t) {
    const std::string what = spec_.name;
    if (given_) given_->setChecked(!t.isEmpty());
    if (auto* sb = qobject_cast<QSpinBox*>(input_)) {
        double d = number(t, what);
        if (d < sb->minimum() || d > sb->maximum())
            throw of::InvalidInput(what + ": " + t.toStdString() + " is outside [" + std::to_string(sb->minimum()) + ", " +
                                   std::to_string(sb->maximum()) + "]");
        sb->setValue(int(d));
    } else if (auto* ds = qobject_cast<QDoubleSpinBox*>(input_)) {
        double d = number(t, what);
        if (d < ds->minimum() || d > ds->maximum())
            throw of::InvalidInput(what + ": " + t.toStdString() + " is outside [" + std::to_string(ds->minimum()) + ", " +
                                   std::to_string(ds->maximum()) + "]");
        ds->setValue(d);
    } else if (auto* cb = qobject_cast<QCheckBox*>(input_)) {
        cb->setChecked(t == "true" || t == "1" || t == "True");
    } else if (auto* co = qobject_cast<QComboBox*>(input_)) {
        int i = co->findText(t);
        for (int k = 0; i < 0 && k < co->count(); ++k)  // objects also by id
            if (co->itemData(k).isValid() && QString::number(co->itemData(k).toInt()) == t) i = k;
        if (i < 0) throw of::InvalidInput(what + ": '" + t.toStdString() + "' is not one of the choices");
        co->setCurrentIndex(i);
    } else if (auto* le = qobject_cast<QLineEdit*>(input_)) {
        le->setText(t);
    }
}

}  // namespace ofapp
