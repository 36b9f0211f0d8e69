#include "log_widget.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QVBoxLayout>
#include <stdexcept>

namespace ofapp {

namespace {
QString level_name(int level) {
    if (level >= 50) return "critical";
    if (level >= 40) return "error";
    if (level >= 30) return "warning";
    if (level == LogWidget::kScript) return "script";
    if (level >= 20) return "info";
    return "debug";
}
QColor level_color(int level) {
    if (level >= 40) return QColor(190, 0, 0);
    if (level >= 30) return QColor(170, 100, 0);
    if (level == LogWidget::kScript) return QColor(0, 90, 170);
    if (level >= 20) return QColor(30, 30, 30);
    return QColor(120, 120, 120);
}
constexpr int kRoleLevel = Qt::UserRole, kRoleText = Qt::UserRole + 1, kRoleSeq = Qt::UserRole + 2, kRoleSource = Qt::UserRole + 3;
}  // namespace

LogWidget::LogWidget(QWidget* parent) : QWidget(parent) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    level_ = new QComboBox(this);
    level_->addItem("debug and above", 10);
    level_->addItem("info and above", 20);
    level_->addItem("script commands, warnings, errors", kScript);
    level_->addItem("warnings and errors", 30);
    level_->addItem("errors", 40);
    level_->setCurrentIndex(1);
    filter_ = new QLineEdit(this);
    filter_->setPlaceholderText("filter: source or text");
    filter_->setClearButtonEnabled(true);
    auto* copy = new QPushButton("Copy commands", this);
    auto* to_editor = new QPushButton("Commands to editor", this);
    auto* clear = new QPushButton("Clear", this);
    bar->addWidget(level_);
    bar->addWidget(filter_, 1);
    bar->addWidget(copy);
    bar->addWidget(to_editor);
    bar->addWidget(clear);
    lay->addLayout(bar);
    list_ = new QListWidget(this);
    list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    list_->setFont(QFont("monospace"));
    list_->setContextMenuPolicy(Qt::CustomContextMenu);
    lay->addWidget(list_);

    connect(level_, &QComboBox::currentIndexChanged, this, &LogWidget::refilter);
    connect(filter_, &QLineEdit::textChanged, this, &LogWidget::refilter);
    connect(copy, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(selected_script_lines().join("\n")); });
    connect(to_editor, &QPushButton::clicked, this, [this] { Q_EMIT send_to_editor(selected_script_lines().join("\n")); });
    connect(clear, &QPushButton::clicked, this, [this] {
        entries_.clear();
        list_->clear();
    });
    connect(list_, &QListWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
        QMenu menu;
        menu.addAction("Copy", [this] {
            QStringList out;
            for (int i = 0; i < list_->count(); ++i)
                if (list_->item(i)->isSelected()) out << list_->item(i)->data(kRoleText).toString();
            QApplication::clipboard()->setText(out.join("\n"));
        });
        menu.addAction("Send script commands to editor", [this] { Q_EMIT send_to_editor(selected_script_lines().join("\n")); });
        menu.exec(list_->viewport()->mapToGlobal(pos));
    });
}

void LogWidget::add(int level, const QString& source, const QString& message) {
    entries_.push_back({level, source, message});
    QString text = level == kScript ? message : QString("[%1] %2: %3").arg(level_name(level), source, message);
    auto* item = new QListWidgetItem(text, list_);
    item->setData(kRoleLevel, level);
    item->setData(kRoleText, level == kScript ? message : text);
    item->setForeground(level_color(level));
    item->setData(kRoleSource, source);
    item->setHidden(!passes(item));
    if (!item->isHidden()) list_->scrollToBottom();
}

void LogWidget::add_command(qulonglong seq, const QString& summary) {
    add(kScript, "script", summary);
    entries_.back().seq = seq;
    list_->item(list_->count() - 1)->setData(kRoleSeq, seq);
}

bool LogWidget::passes(const QListWidgetItem* item) const {
    if (item->data(kRoleLevel).toInt() < level_->currentData().toInt()) return false;
    QString f = filter_->text().trimmed();
    return f.isEmpty() || item->data(kRoleSource).toString().contains(f, Qt::CaseInsensitive) ||
           item->text().contains(f, Qt::CaseInsensitive);
}

void LogWidget::refilter() {
    for (int i = 0; i < list_->count(); ++i) list_->item(i)->setHidden(!passes(list_->item(i)));
}

void LogWidget::set_filter_text(const QString& text) { filter_->setText(text); }

void LogWidget::set_min_level(int level) {
    int i = level_->findData(level);
    if (i < 0) throw std::invalid_argument("log level must be 10, 20, 25, 30 or 40");
    level_->setCurrentIndex(i);
}

int LogWidget::min_level() const { return level_->currentData().toInt(); }

QStringList LogWidget::shown() const {
    QStringList out;
    for (int i = 0; i < list_->count(); ++i)
        if (!list_->item(i)->isHidden()) out << list_->item(i)->text();
    return out;
}

int LogWidget::count_at_least(int level) const {
    int n = 0;
    for (auto& e : entries_) n += e.level >= level && e.level != kScript;
    return n;
}

QStringList LogWidget::selected_script_lines() const {
    QStringList out;
    bool any = !list_->selectedItems().isEmpty();
    for (int i = 0; i < list_->count(); ++i) {  // in log order, not in the order they were selected
        QListWidgetItem* item = list_->item(i);
        if ((any && !item->isSelected()) || item->data(kRoleLevel).toInt() != kScript) continue;
        QString full = full_line_ ? full_line_(item->data(kRoleSeq).toULongLong()) : QString();
        out << (full.isEmpty() ? item->data(kRoleText).toString() : full);
    }
    return out;
}

}  // namespace ofapp
