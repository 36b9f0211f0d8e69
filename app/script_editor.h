#pragma once
// ScriptEditor: open, edit, save and run .py files in the console's
// namespace (of, scene, np, app bound). Run sends the text to the console,
// so output and tracebacks appear there and errors in the log.
#include <QString>
#include <QWidget>

class QLabel;
class QPlainTextEdit;

namespace ofapp {

class PythonConsole;

class ScriptEditor : public QWidget {
    Q_OBJECT
public:
    explicit ScriptEditor(PythonConsole& console, QWidget* parent = nullptr);

    bool open(const QString& path);    // false (and a logged error) when unreadable
    bool save(const QString& path);    // atomic (QSaveFile)
    bool save_current();               // to the open file, or asks for a name
    bool run();                        // runs the editor's text; false on an exception
    void append_text(const QString& text);
    QString text() const;
    void set_text(const QString& text);
    const QString& path() const { return path_; }
    bool modified() const;

private:
    void update_title();
    PythonConsole& console_;
    QPlainTextEdit* edit_ = nullptr;
    QLabel* title_ = nullptr;
    QString path_;
};

}  // namespace ofapp
