#pragma once
// LogWidget: the logger's records with their levels, and the script
// commands operations emit (the Python lines of the script log), in one
// list. A level filter hides what is below it; selected script lines can
// be copied to the clipboard or sent to the script editor.
#include <QString>
#include <QWidget>
#include <vector>

class QComboBox;
class QListWidget;

namespace ofapp {

struct LogEntry {
    int level;       // 10 debug, 20 info, 30 warning, 40 error; 25: a script command
    QString source;  // plug-in / module, "script" for commands
    QString message;
};

class LogWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int kScript = 25;
    explicit LogWidget(QWidget* parent = nullptr);

    void add(int level, const QString& source, const QString& message);
    void add_script_command(const QString& line) { add(kScript, "script", line); }
    const std::vector<LogEntry>& entries() const { return entries_; }
    int count_at_least(int level) const;
    QStringList selected_script_lines() const;  // selection, or every command when nothing is selected
    QListWidget* list() const { return list_; }
    void set_min_level(int level);   // as choosing it in the filter box does
    QStringList shown() const;       // the lines the filter leaves visible

Q_SIGNALS:
    void send_to_editor(const QString& text);

private:
    void refilter();
    std::vector<LogEntry> entries_;
    QListWidget* list_ = nullptr;
    QComboBox* level_ = nullptr;
};

}  // namespace ofapp
