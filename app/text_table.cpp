#include "text_table.h"

#include <QHeaderView>
#include <QTableWidget>

namespace ofapp {

QTableWidget* make_text_table(QWidget* parent, const char* object_name, const QStringList& headers) {
    auto* t = new QTableWidget(0, int(headers.size()), parent);
    t->setObjectName(object_name);
    t->setHorizontalHeaderLabels(headers);
    t->horizontalHeader()->setStretchLastSection(true);
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    return t;
}

void fill_text_table(QTableWidget* t, const std::vector<std::vector<std::string>>& rows) {
    t->setRowCount(int(rows.size()));
    for (int r = 0; r < int(rows.size()); ++r)
        for (int c = 0; c < t->columnCount() && c < int(rows[size_t(r)].size()); ++c)
            t->setItem(r, c, new QTableWidgetItem(QString::fromStdString(rows[size_t(r)][size_t(c)])));
}

}  // namespace ofapp
