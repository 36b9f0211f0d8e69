#pragma once
// A read-only table of text rows, as the Network and Devices docks list
// peers, filters, heard instances and device bindings: whole rows selected,
// no editing, the last column stretched.
#include <QStringList>
#include <string>
#include <vector>

class QTableWidget;
class QWidget;

namespace ofapp {

QTableWidget* make_text_table(QWidget* parent, const char* object_name, const QStringList& headers);
// One table row per row; cells beyond the table's columns are left out.
void fill_text_table(QTableWidget* t, const std::vector<std::vector<std::string>>& rows);

}  // namespace ofapp
