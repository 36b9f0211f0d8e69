#pragma once
// PythonConsole: an interactive prompt on the app's embedded interpreter,
// in the namespace scripts see (of, scene, np, app). Multi-line blocks
// continue with "..." until an empty line (code.InteractiveConsole), Up /
// Down walk the history, Tab completes names and attributes (rlcompleter),
// stdout and stderr of each command are captured into the output pane.
#include <QLineEdit>
#include <QStringList>
#include <QWidget>
#include <pybind11/pybind11.h>

class QLabel;
class QPlainTextEdit;

namespace ofapp {

namespace py = pybind11;

class ConsoleInput : public QLineEdit {
    Q_OBJECT
public:
    using QLineEdit::QLineEdit;

Q_SIGNALS:
    void history_step(int delta);  // -1 older, +1 newer
    void complete_requested();
    void paste_lines(const QString& text);

protected:
    void keyPressEvent(QKeyEvent* e) override;
    bool event(QEvent* e) override;  // Tab must not move the focus
};

class PythonConsole : public QWidget {
    Q_OBJECT
public:
    explicit PythonConsole(py::object console, QWidget* parent = nullptr);  // console: openflipper.app.Console
    ~PythonConsole() override;

    // Runs one input line as if typed; returns true while a block continues.
    bool execute(const QString& line);
    // Runs a whole script in the console namespace (the script editor); false on an exception.
    bool run_source(const QString& source, const QString& filename);
    ConsoleInput* input() const { return input_; }
    QString output_text() const;
    const QStringList& history() const { return history_; }

Q_SIGNALS:
    void executed();  // after each command or script: the scene may have changed

private:
    void on_return();
    void step_history(int delta);
    void complete();
    void append(const QString& text, const QColor& color);
    // Runs fn with sys.stdout / sys.stderr captured into the output pane.
    bool captured(const std::function<void()>& fn);

    py::object console_;
    ConsoleInput* input_ = nullptr;
    QLabel* prompt_ = nullptr;
    QPlainTextEdit* output_ = nullptr;
    QStringList history_;
    int history_pos_ = 0;
    bool more_ = false;
};

}  // namespace ofapp
