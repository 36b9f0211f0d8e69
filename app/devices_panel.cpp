#include "devices_panel.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <map>
#include <pybind11/stl.h>
#include <string>
#include <tuple>
#include <vector>

#include "python_env.h"
#include "text_table.h"

namespace ofapp {

namespace {
py::object panel() { return py::module_::import("openflipper.devices.app_panel"); }
}  // namespace

DevicesPanel::DevicesPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    devices_ = new QTreeWidget(this);
    devices_->setObjectName("device_list");
    devices_->setHeaderLabels({"device", "state", "detail"});
    devices_->setRootIsDecorated(true);
    layout->addWidget(devices_, 2);

    bindings_ = make_text_table(this, "device_bindings", {"device", "kind", "id", "action", "parameters"});
    layout->addWidget(bindings_, 2);

    new_binding_ = new QLineEdit(this);
    new_binding_->setObjectName("new_binding");
    new_binding_->setPlaceholderText(R"({"device": "pad", "kind": "button", "id": 304, "action": "mouse_button", "button": "left"})");
    layout->addWidget(new_binding_);

    auto* buttons = new QHBoxLayout;
    auto button = [&](const QString& text, auto fn) {
        auto* b = new QPushButton(text, this);
        connect(b, &QPushButton::clicked, this, fn);
        buttons->addWidget(b);
    };
    button("Add", [this] {
        QString text = new_binding_->text().trimmed();
        if (!text.isEmpty() && call("add_binding", text)) new_binding_->clear();
    });
    button("Remove", [this] {
        int row = bindings_->currentRow();
        if (row >= 0) call("remove_binding", QString(), row);
    });
    button("Load...", [this] {
        QString p = QFileDialog::getOpenFileName(this, "Load a device mapping", QString(), "Device mappings (*.json)");
        if (!p.isEmpty()) call("load", p);
    });
    button("Save...", [this] {
        QString p = QFileDialog::getSaveFileName(this, "Save the device mapping", QString(), "Device mappings (*.json)");
        if (!p.isEmpty()) call("save", p);
    });
    button("Start", [this] {
        if (call("start")) tick_timer_.start();
    });
    button("Stop", [this] {
        tick_timer_.stop();
        call("stop");
    });
    layout->addLayout(buttons);
    status_ = new QLabel(this);
    layout->addWidget(status_);

    tick_timer_.setInterval(16);
    connect(&tick_timer_, &QTimer::timeout, this, &DevicesPanel::tick);
    // Counters, plugged devices and scripted mapping edits change by themselves: refresh while shown.
    refresh_timer_.setInterval(1000);
    connect(&refresh_timer_, &QTimer::timeout, this, &DevicesPanel::refresh);
}

bool DevicesPanel::call(const char* fn, const QString& arg, int index) {
    bool ok = with_python(std::string("devices: ") + fn, [&] {
        py::object f = panel().attr(fn);
        if (!arg.isNull()) f(arg.toStdString());
        else if (index >= 0) f(index);
        else f();
    }, true);
    refresh();
    return ok;
}

void DevicesPanel::refresh() {
    refresh_devices();
    refresh_bindings();
}

void DevicesPanel::refresh_devices() {
    with_python("devices: listing", [this] {
        auto rows = panel().attr("device_rows")().cast<std::vector<std::tuple<std::string, std::string, std::string, std::string>>>();
        devices_->clear();
        std::map<std::string, QTreeWidgetItem*> sections;
        for (const auto& [section, name, state, detail] : rows) {
            QTreeWidgetItem*& top = sections[section];
            if (!top) {
                top = new QTreeWidgetItem(devices_, {section == "kind" ? "kinds" : section == "found" ? "found here" : "open"});
                top->setExpanded(true);
            }
            new QTreeWidgetItem(top, {QString::fromStdString(name), QString::fromStdString(state), QString::fromStdString(detail)});
        }
        status_->setText(QString::fromStdString(panel().attr("status")().cast<std::string>()));
    }, true);
}

void DevicesPanel::refresh_bindings() {
    with_python("devices: bindings", [this] {
        auto rows = panel().attr("binding_rows")().cast<std::vector<std::vector<std::string>>>();
        if (rows == shown_bindings_) return;  // unchanged: keep the selection
        shown_bindings_ = rows;
        fill_text_table(bindings_, rows);
    }, true);
}

void DevicesPanel::tick() {
    with_python("devices: tick", [] { panel().attr("tick")(); });
}

void DevicesPanel::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    refresh();
    refresh_timer_.start();
}

void DevicesPanel::hideEvent(QHideEvent* e) {
    refresh_timer_.stop();
    QWidget::hideEvent(e);
}

}  // namespace ofapp
