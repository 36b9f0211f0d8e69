#include "python_console.h"

#include <QApplication>
#include <QRegularExpression>
#include <algorithm>
#include <QClipboard>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QVBoxLayout>

#include "openflipper/core/logger.h"
#include "python_env.h"

namespace ofapp {

void ConsoleInput::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Up) return Q_EMIT history_step(-1);
    if (e->key() == Qt::Key_Down) return Q_EMIT history_step(+1);
    if (e->matches(QKeySequence::Paste)) {
        QString t = QApplication::clipboard()->text();
        if (t.contains('\n')) return Q_EMIT paste_lines(t);
    }
    QLineEdit::keyPressEvent(e);
}

bool ConsoleInput::event(QEvent* e) {
    if (e->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(e)->key() == Qt::Key_Tab) {
        // Tab at the start of a line indents (blocks); elsewhere it completes.
        if (text().left(cursorPosition()).trimmed().isEmpty()) insert("    ");
        else Q_EMIT complete_requested();
        return true;
    }
    return QLineEdit::event(e);
}

PythonConsole::PythonConsole(py::object console, QWidget* parent) : QWidget(parent), console_(std::move(console)) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    output_ = new QPlainTextEdit(this);
    output_->setReadOnly(true);
    output_->setFont(QFont("monospace"));
    output_->setMaximumBlockCount(20000);
    lay->addWidget(output_, 1);
    auto* row = new QHBoxLayout;
    prompt_ = new QLabel(">>>", this);
    prompt_->setFont(QFont("monospace"));
    input_ = new ConsoleInput(this);
    input_->setFont(QFont("monospace"));
    input_->setObjectName("console_input");
    row->addWidget(prompt_);
    row->addWidget(input_, 1);
    lay->addLayout(row);
    append("openflipper console: of (the package), scene (of.app.scene), np; of.app.view, of.app.window\n", QColor(0, 90, 170));
    connect(input_, &QLineEdit::returnPressed, this, &PythonConsole::on_return);
    connect(input_, &ConsoleInput::history_step, this, &PythonConsole::step_history);
    connect(input_, &ConsoleInput::complete_requested, this, &PythonConsole::complete);
    connect(input_, &ConsoleInput::paste_lines, this, [this](const QString& text) {
        for (const QString& line : text.split('\n')) execute(line);
    });
}

PythonConsole::~PythonConsole() {
    py::gil_scoped_acquire gil;
    console_ = py::object();
}

void PythonConsole::append(const QString& text, const QColor& color) {
    if (text.isEmpty()) return;
    QTextCharFormat fmt;
    fmt.setForeground(color);
    QTextCursor c = output_->textCursor();
    c.movePosition(QTextCursor::End);
    c.insertText(text, fmt);
    output_->verticalScrollBar()->setValue(output_->verticalScrollBar()->maximum());
}

QString PythonConsole::output_text() const { return output_->toPlainText(); }

bool PythonConsole::captured(const std::function<void()>& fn) {
    QString out, err;
    bool ok = with_python("console", [&] {
        py::object sys = py::module_::import("sys"), io = py::module_::import("io");
        py::object o = io.attr("StringIO")(), e = io.attr("StringIO")();
        py::object old_o = sys.attr("stdout"), old_e = sys.attr("stderr");
        sys.attr("stdout") = o;
        sys.attr("stderr") = e;
        auto restore = [&] {
            sys.attr("stdout") = old_o;
            sys.attr("stderr") = old_e;
            out = QString::fromStdString(o.attr("getvalue")().cast<std::string>());
            err = QString::fromStdString(e.attr("getvalue")().cast<std::string>());
        };
        try {
            fn();
        } catch (py::error_already_set& ex) {
            if (!ex.matches(PyExc_SystemExit)) {
                restore();
                throw;
            }
            // exit() would end the interpreter under the window: refuse it.
            e.attr("write")("SystemExit ignored in the console; use of.app.quit()\n");
        }
        restore();
    });
    append(out, QColor(20, 20, 20));
    append(err, QColor(190, 0, 0));
    return ok;
}

bool PythonConsole::execute(const QString& line) {
    append((more_ ? "... " : ">>> ") + line + "\n", QColor(0, 90, 170));
    if (!line.trimmed().isEmpty() && (history_.isEmpty() || history_.back() != line)) history_ << line;
    history_pos_ = int(history_.size());
    bool more = false;
    captured([&] { more = console_.attr("push")(line.toStdString()).cast<bool>(); });
    more_ = more;
    prompt_->setText(more_ ? "..." : ">>>");
    if (!more_) Q_EMIT executed();
    return more_;
}

bool PythonConsole::run_source(const QString& source, const QString& filename) {
    append("# running " + filename + "\n", QColor(0, 90, 170));
    bool failed = false;
    captured([&] {
        try {
            console_.attr("run_source")(source.toStdString(), filename.toStdString());
        } catch (py::error_already_set& e) {
            if (e.matches(PyExc_SystemExit)) throw;
            failed = true;
            // The traceback goes to the pane (stderr) and to the log as an error.
            std::string text = format_exception(e);
            py::module_::import("sys").attr("stderr").attr("write")(text);
            of::log().error("script", filename.toStdString() + " failed:\n" + text);
        }
    });
    Q_EMIT executed();
    return !failed;
}

void PythonConsole::on_return() {
    QString line = input_->text();
    input_->clear();
    execute(line);
}

void PythonConsole::step_history(int delta) {
    if (history_.isEmpty()) return;
    history_pos_ = std::clamp(history_pos_ + delta, 0, int(history_.size()));
    input_->setText(history_pos_ < int(history_.size()) ? history_[history_pos_] : QString());
}

void PythonConsole::complete() {
    QString before = input_->text().left(input_->cursorPosition()), after = input_->text().mid(input_->cursorPosition());
    QStringList options;
    with_python("completion", [&] {
        for (auto c : console_.attr("complete")(before.toStdString())) options << QString::fromStdString(c.cast<std::string>());
    });
    if (options.isEmpty()) return;
    QString common = options.front();
    for (const QString& o : options)
        while (!o.startsWith(common)) common.chop(1);
    if (common.size() > before.size()) {
        input_->setText(common + after);
        input_->setCursorPosition(int(common.size()));
    }
    if (options.size() > 1) {
        QStringList tails;
        for (const QString& o : options) tails << o.mid(o.lastIndexOf(QRegularExpression("[^A-Za-z0-9_(]")) + 1);
        append(tails.join("  ") + "\n", QColor(110, 110, 110));
    }
}

}  // namespace ofapp
