#include "toolbox.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QToolBox>
#include <QVBoxLayout>

#include "openflipper/core/logger.h"
#include "param_widget.h"

namespace ofapp {

FunctionForm::FunctionForm(const of::FunctionSpec& spec, of::Scene& scene, JobTracker& jobs, QWidget* parent)
    : QGroupBox(QString::fromStdString(spec.name), parent), plugin_(spec.plugin), name_(spec.name), jobs_(jobs) {
    setObjectName(QString::fromStdString(spec.qualified_name()));
    setToolTip(QString::fromStdString(spec.doc));
    auto* outer = new QVBoxLayout(this);
    auto* doc = new QLabel(QString::fromStdString(spec.doc), this);
    doc->setWordWrap(true);
    doc->setStyleSheet("color: gray;");
    outer->addWidget(doc);
    auto* form = new QFormLayout;
    for (const of::ParamSpec& p : spec.params) {
        auto* w = new ParamWidget(p, scene, this);
        params_.push_back(w);
        QString label = QString::fromStdString(p.name) + (p.required ? " *" : "");
        form->addRow(label, w);
    }
    outer->addLayout(form);
    auto* row = new QHBoxLayout;
    run_ = new QPushButton(spec.long_running ? "Run (job)" : "Run", this);
    run_->setObjectName("run");
    cancel_ = new QPushButton("Cancel", this);
    cancel_->setObjectName("cancel");
    bar_ = new QProgressBar(this);
    bar_->setRange(0, 1000);
    bar_->setTextVisible(true);
    cancel_->hide();
    bar_->hide();
    row->addWidget(run_);
    row->addWidget(bar_, 1);
    row->addWidget(cancel_);
    outer->addLayout(row);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    outer->addWidget(status_);
    connect(run_, &QPushButton::clicked, this, &FunctionForm::run);
    connect(cancel_, &QPushButton::clicked, this, [this] {
        if (job_ >= 0) jobs_.cancel(job_);
    });
    connect(&jobs_, &JobTracker::progress, this, &FunctionForm::on_progress);
    connect(&jobs_, &JobTracker::finished, this, &FunctionForm::on_finished);
}

ParamWidget* FunctionForm::param(const std::string& name) const {
    for (auto* p : params_)
        if (p->spec().name == name) return p;
    return nullptr;
}

double FunctionForm::progress() const { return bar_->value() / 1000.0; }

void FunctionForm::refresh_objects() {
    for (auto* p : params_) p->refresh_objects();
}

void FunctionForm::run() {
    if (job_ >= 0) return;
    try {
        of::Args args;
        for (auto* p : params_)
            if (auto v = p->value()) args[p->spec().name] = *v;
        job_ = jobs_.start(plugin_, name_, args);
    } catch (const std::exception& e) {
        last_state_ = "failed";
        last_message_ = e.what();
        status_->setText(QString("<span style='color:#b00'>%1</span>").arg(QString(e.what()).toHtmlEscaped()));
        of::log().error("toolbox", plugin_ + "." + name_ + ": " + e.what());
        return;
    }
    run_->setEnabled(false);
    bar_->setValue(0);
    bar_->show();
    cancel_->show();
    status_->setText("running...");
}

void FunctionForm::on_progress(int id, double fraction, const QString& stage) {
    if (id != job_) return;
    bar_->setValue(int(fraction * 1000));
    bar_->setFormat(stage.isEmpty() ? "%p%" : stage + " %p%");
}

void FunctionForm::on_finished(int id, const QString& state, const QString& message) {
    if (id != job_) return;
    job_ = -1;
    last_state_ = state;
    last_message_ = message;
    run_->setEnabled(true);
    bar_->hide();
    cancel_->hide();
    QString color = state == "finished" ? "#060" : state == "cancelled" ? "#960" : "#b00";
    status_->setText(QString("<span style='color:%1'>%2: %3</span>").arg(color, state, message.toHtmlEscaped()));
}

ToolboxPanel::ToolboxPanel(of::Scene& scene, JobTracker& jobs, QWidget* parent) : QWidget(parent), scene_(scene), jobs_(jobs) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    pages_ = new QToolBox(this);
    lay->addWidget(pages_);
    rebuild();
}

std::string ToolboxPanel::registry_signature() {
    std::string sig;
    for (const of::FunctionSpec* f : of::FunctionRegistry::instance().functions()) {
        sig += f->qualified_name() + "(";
        for (auto& p : f->params) sig += p.name + ",";
        sig += ");";
    }
    return sig;
}

void ToolboxPanel::rebuild_if_changed() {
    for (auto& [k, f] : forms_)
        if (f->busy()) return;  // not under a running job's form
    if (registry_signature() != signature_) rebuild();
}

void ToolboxPanel::rebuild() {
    signature_ = registry_signature();
    while (pages_->count() > 0) {
        QWidget* w = pages_->widget(0);
        pages_->removeItem(0);
        delete w;
    }
    forms_.clear();
    auto& reg = of::FunctionRegistry::instance();
    for (const std::string& plugin : reg.plugins()) {
        auto fns = reg.functions(plugin);
        if (fns.empty()) continue;
        auto* scroll = new QScrollArea;
        scroll->setWidgetResizable(true);
        auto* inner = new QWidget;
        auto* v = new QVBoxLayout(inner);
        for (const of::FunctionSpec* f : fns) {
            auto* page = new FunctionForm(*f, scene_, jobs_, inner);
            forms_[f->qualified_name()] = page;
            v->addWidget(page);
        }
        v->addStretch(1);
        scroll->setWidget(inner);
        pages_->addItem(scroll, QString::fromStdString(plugin) + QString(" (%1)").arg(fns.size()));
    }
}

void ToolboxPanel::refresh_objects() {
    for (auto& [k, f] : forms_) f->refresh_objects();
}

FunctionForm* ToolboxPanel::form(const std::string& plugin, const std::string& name) const {
    auto it = forms_.find(plugin + "." + name);
    return it == forms_.end() ? nullptr : it->second;
}

void ToolboxPanel::show_form(FunctionForm* f) {
    for (int i = 0; i < pages_->count(); ++i) {
        auto* scroll = static_cast<QScrollArea*>(pages_->widget(i));
        if (scroll->widget()->isAncestorOf(f)) {
            pages_->setCurrentIndex(i);
            scroll->ensureWidgetVisible(f);
        }
    }
}

}  // namespace ofapp
