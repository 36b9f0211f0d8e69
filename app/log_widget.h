#pragma once
// LogWidget: the logger's records with their levels, and the scene's
// recorded commands (as script-log lines, big arrays summarized), in one
// list, from before the window existed on (log_feed.h). A level filter
// hides what is below it, a text filter what matches neither source nor
// message; selected commands can be
// copied to the clipboard or sent to the script editor as their full,
// replayable lines.
#include <QString>
#include <QWidget>
#include <functional>
#include <vector>

class QComboBox;
class QLineEdit;
class QListWidget;
class QListWidgetItem;

namespace ofapp {

struct LogEntry {
    int level;       // 10 debug, 20 info, 30 warning, 40 error, 50 critical (Python's levels); 25: a script command
    QString source;  // plug-in / module, "script" for commands
    QString message;
    qulonglong seq = 0;  // a command's sequence number
};

class LogWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int kScript = 25;
    explicit LogWidget(QWidget* parent = nullptr);

    void add(int level, const QString& source, const QString& message);
    void add_command(qulonglong seq, const QString& summary);
    // Gives a command's full line by its sequence number (the recorder keeps the commands).
    void set_full_line(std::function<QString(qulonglong)> fn) { full_line_ = std::move(fn); }
    const std::vector<LogEntry>& entries() const { return entries_; }
    int count_at_least(int level) const;
    QStringList selected_script_lines() const;  // selection, or every command when nothing is selected
    QListWidget* list() const { return list_; }
    void set_min_level(int level);   // as choosing it in the filter box does
    int min_level() const;
    void set_filter_text(const QString& text);  // as typing it in the filter field does
    QStringList shown() const;       // the lines the filter leaves visible

Q_SIGNALS:
    void send_to_editor(const QString& text);

private:
    void refilter();
    bool passes(const QListWidgetItem* item) const;
    std::vector<LogEntry> entries_;
    QListWidget* list_ = nullptr;
    QComboBox* level_ = nullptr;
    QLineEdit* filter_ = nullptr;
    std::function<QString(qulonglong)> full_line_;
};

}  // namespace ofapp
