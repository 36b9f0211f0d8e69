#include "script_editor.h"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QVBoxLayout>

#include "openflipper/core/logger.h"
#include "python_console.h"

namespace ofapp {

ScriptEditor::ScriptEditor(PythonConsole& console, QWidget* parent) : QWidget(parent), console_(console) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    title_ = new QLabel(this);
    auto* b_new = new QPushButton("New", this);
    auto* b_open = new QPushButton("Open...", this);
    auto* b_save = new QPushButton("Save", this);
    auto* b_save_as = new QPushButton("Save as...", this);
    auto* b_run = new QPushButton("Run", this);
    b_run->setObjectName("run_script");
    b_run->setToolTip("Run the script in the console's namespace (Ctrl+R)");
    b_run->setShortcut(QKeySequence("Ctrl+R"));
    bar->addWidget(title_, 1);
    for (auto* b : {b_new, b_open, b_save, b_save_as, b_run}) bar->addWidget(b);
    lay->addLayout(bar);
    edit_ = new QPlainTextEdit(this);
    edit_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    edit_->setTabStopDistance(4 * edit_->fontMetrics().horizontalAdvance(' '));
    edit_->setPlaceholderText("# a Python script: of, scene, np and app are bound\n");
    lay->addWidget(edit_, 1);
    update_title();

    connect(edit_, &QPlainTextEdit::modificationChanged, this, &ScriptEditor::update_title);
    connect(b_new, &QPushButton::clicked, this, [this] {
        path_.clear();
        edit_->clear();
        edit_->document()->setModified(false);
        update_title();
    });
    connect(b_open, &QPushButton::clicked, this, [this] {
        QString p = QFileDialog::getOpenFileName(this, "Open script", QString(), "Python (*.py);;All files (*)");
        if (!p.isEmpty()) open(p);
    });
    connect(b_save, &QPushButton::clicked, this, &ScriptEditor::save_current);
    connect(b_save_as, &QPushButton::clicked, this, [this] {
        QString p = QFileDialog::getSaveFileName(this, "Save script", path_, "Python (*.py)");
        if (!p.isEmpty()) save(p);
    });
    connect(b_run, &QPushButton::clicked, this, &ScriptEditor::run);
}

bool ScriptEditor::open(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        of::log().error("editor", "cannot open " + path.toStdString() + ": " + f.errorString().toStdString());
        return false;
    }
    edit_->setPlainText(QString::fromUtf8(f.readAll()));
    edit_->document()->setModified(false);
    path_ = path;
    update_title();
    return true;
}

bool ScriptEditor::save(const QString& path) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text) || f.write(edit_->toPlainText().toUtf8()) < 0 || !f.commit()) {
        of::log().error("editor", "cannot save " + path.toStdString() + ": " + f.errorString().toStdString());
        return false;
    }
    path_ = path;
    edit_->document()->setModified(false);
    update_title();
    of::log().info("editor", "saved " + path.toStdString());
    return true;
}

bool ScriptEditor::save_current() {
    if (path_.isEmpty()) {
        QString p = QFileDialog::getSaveFileName(this, "Save script", QString(), "Python (*.py)");
        return !p.isEmpty() && save(p);
    }
    return save(path_);
}

bool ScriptEditor::run() { return console_.run_source(edit_->toPlainText(), path_.isEmpty() ? "<editor>" : path_); }

void ScriptEditor::append_text(const QString& text) {
    QString t = edit_->toPlainText();
    if (!t.isEmpty() && !t.endsWith('\n')) edit_->appendPlainText("");
    edit_->moveCursor(QTextCursor::End);
    edit_->insertPlainText(text.endsWith('\n') ? text : text + "\n");
}

QString ScriptEditor::text() const { return edit_->toPlainText(); }
void ScriptEditor::set_text(const QString& text) { edit_->setPlainText(text); }
bool ScriptEditor::modified() const { return edit_->document()->isModified(); }

void ScriptEditor::update_title() {
    QString name = path_.isEmpty() ? QString("untitled") : QFileInfo(path_).fileName();
    title_->setText(name + (modified() ? " *" : ""));
}

}  // namespace ofapp
