#pragma once
// Toolboxes generated from the function registry: one page per plug-in,
// one form per function with a typed widget per parameter (defaults,
// ranges, choices from the ParamSpecs), a Run button, and while the job
// runs a progress bar with Cancel. Nothing is hand-written per plug-in.
#include <QGroupBox>
#include <QWidget>
#include <map>
#include <vector>

#include "job_tracker.h"
#include "openflipper/core/function_registry.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QToolBox;

namespace ofapp {

class ParamWidget;

class FunctionForm : public QGroupBox {
    Q_OBJECT
public:
    FunctionForm(const of::FunctionSpec& spec, of::Scene& scene, JobTracker& jobs, QWidget* parent = nullptr);
    const std::string& plugin() const { return plugin_; }
    const std::string& name() const { return name_; }
    ParamWidget* param(const std::string& name) const;  // nullptr when there is none
    const std::vector<ParamWidget*>& params() const { return params_; }
    QPushButton* run_button() const { return run_; }
    QPushButton* cancel_button() const { return cancel_; }
    bool busy() const { return job_ >= 0; }
    double progress() const;  // the progress bar, 0..1
    void run();  // what Run does: collect the values, start the job
    void refresh_objects();
    QString last_state() const { return last_state_; }   // of the last job: finished / failed / cancelled
    QString last_message() const { return last_message_; }

private:
    void on_progress(int id, double fraction, const QString& stage);
    void on_finished(int id, const QString& state, const QString& message);

    std::string plugin_, name_;
    JobTracker& jobs_;
    std::vector<ParamWidget*> params_;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QProgressBar* bar_ = nullptr;
    QLabel* status_ = nullptr;
    int job_ = -1;
    QString last_state_, last_message_;
};

class ToolboxPanel : public QWidget {
    Q_OBJECT
public:
    ToolboxPanel(of::Scene& scene, JobTracker& jobs, QWidget* parent = nullptr);
    void rebuild();             // after plug-ins (re)load
    void rebuild_if_changed();  // when the registry's functions differ from the forms'
    static std::string registry_signature();
    void refresh_objects();  // object choices follow the scene
    FunctionForm* form(const std::string& plugin, const std::string& name) const;
    void show_form(FunctionForm* f);  // opens its page

private:
    of::Scene& scene_;
    JobTracker& jobs_;
    QToolBox* pages_ = nullptr;
    std::map<std::string, FunctionForm*> forms_;  // "plugin.name"
    std::string signature_;
};

}  // namespace ofapp
