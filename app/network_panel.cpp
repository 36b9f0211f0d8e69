#include "network_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <pybind11/stl.h>
#include <string>
#include <vector>

#include "python_env.h"
#include "text_table.h"

namespace ofapp {

namespace {

py::object panel() { return py::module_::import("openflipper.net.app_panel"); }

// Python tuples of mixed fields as text rows.
std::vector<std::vector<std::string>> rows_of(const py::object& rows) {
    std::vector<std::vector<std::string>> out;
    for (py::handle row : rows) {
        std::vector<std::string> cells;
        for (py::handle cell : row) cells.push_back(py::str(cell).cast<std::string>());
        out.push_back(std::move(cells));
    }
    return out;
}

}  // namespace

NetworkPanel::NetworkPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    serve_ = new QLineEdit("127.0.0.1:5899", this);
    serve_->setObjectName("net_serve");
    serve_->setToolTip("address to listen on (empty: dial only)");
    connect_ = new QLineEdit(this);
    connect_->setObjectName("net_connect");
    connect_->setPlaceholderText("tcp://host:port, ... (peers to dial)");
    keys_ = new QLineEdit("~/.openflipper/keys", this);
    keys_->setObjectName("net_keys");
    keys_->setToolTip("the key pair and trust file (openflipper keys)");
    role_ = new QComboBox(this);
    role_->setObjectName("net_role");
    role_->addItems({"both", "server", "client"});
    accept_work_ = new QCheckBox("accept work (scene.network.map)", this);
    form->addRow("serve", serve_);
    form->addRow("connect", connect_);
    form->addRow("keys", keys_);
    form->addRow("role", role_);
    form->addRow(accept_work_);
    layout->addLayout(form);

    auto* buttons = new QHBoxLayout;
    auto button = [&](QBoxLayout* into, const QString& text, auto fn) {
        auto* b = new QPushButton(text, this);
        QObject::connect(b, &QPushButton::clicked, this, fn);
        into->addWidget(b);
    };
    button(buttons, "Start", [this] {
        call("network: start", [this] {
            std::vector<std::string> dial;
            for (const QString& a : connect_->text().split(',', Qt::SkipEmptyParts)) dial.push_back(a.trimmed().toStdString());
            std::string serve = serve_->text().trimmed().toStdString();
            panel().attr("start")(serve.empty() ? py::none() : py::object(py::str(serve)), dial, role_->currentText().toStdString(),
                                  py::arg("keys") = keys_->text().trimmed().toStdString(),
                                  py::arg("accept_work") = accept_work_->isChecked());
        });
    });
    button(buttons, "Stop", [this] { call("network: stop", [] { panel().attr("stop")(); }); });
    layout->addLayout(buttons);
    QObject::connect(role_, &QComboBox::textActivated, this, [this](const QString& r) {
        if (panel().attr("running")().cast<bool>()) call("network: role", [&r] { panel().attr("set_role")(r.toStdString()); });
    });
    QObject::connect(accept_work_, &QCheckBox::toggled, this, [this](bool on) {
        if (panel().attr("running")().cast<bool>()) call("network: accept work", [on] { panel().attr("set_accept_work")(on); });
    });

    peers_ = make_text_table(this, "net_peers", {"peer", "role", "direction", "endpoint", "key", "filter"});
    layout->addWidget(peers_, 2);

    filters_ = make_text_table(this, "net_filters", {"peer", "send", "take"});
    layout->addWidget(filters_, 1);
    auto* filter_row = new QHBoxLayout;
    filter_peer_ = new QLineEdit("*", this);
    filter_send_ = new QLineEdit(this);
    filter_send_->setPlaceholderText("send: e.g. view");
    filter_take_ = new QLineEdit(this);
    filter_take_->setPlaceholderText("take: e.g. * -command.algorithm.*");
    filter_row->addWidget(filter_peer_);
    filter_row->addWidget(filter_send_);
    filter_row->addWidget(filter_take_);
    button(filter_row, "Set", [this] {
        call("network: filter", [this] {
            panel().attr("set_filter")(filter_peer_->text().toStdString(), filter_send_->text().toStdString(),
                                       filter_take_->text().toStdString());
        });
    });
    button(filter_row, "Clear", [this] {
        int row = filters_->currentRow();
        if (row >= 0 && filters_->item(row, 0))
            call("network: clear filter", [this, row] { panel().attr("clear_filter")(filters_->item(row, 0)->text().toStdString()); });
    });
    layout->addLayout(filter_row);

    heard_ = make_text_table(this, "net_heard", {"heard", "endpoint", "key", "connected"});
    layout->addWidget(heard_, 1);
    auto* heard_row = new QHBoxLayout;
    button(heard_row, "Connect to heard", [this] {
        int row = heard_->currentRow();
        if (row >= 0) call("network: connect", [row] { panel().attr("connect_heard")(row); });
    });
    layout->addLayout(heard_row);

    status_ = new QLabel(this);
    status_->setObjectName("net_status");
    status_->setWordWrap(true);
    layout->addWidget(status_);

    // Peers come and go, and scripts start networks: refresh while shown.
    refresh_timer_.setInterval(1000);
    QObject::connect(&refresh_timer_, &QTimer::timeout, this, &NetworkPanel::refresh);
}

bool NetworkPanel::call(const std::string& what, const std::function<void()>& fn) {
    bool ok = with_python(what, fn, true);
    refresh();
    return ok;
}

void NetworkPanel::refresh() {
    with_python("network: listing", [this] {
        py::object p = panel();
        fill_text_table(peers_, rows_of(p.attr("peer_rows")()));
        fill_text_table(filters_, rows_of(p.attr("filter_rows")()));
        fill_text_table(heard_, rows_of(p.attr("heard_rows")()));
        std::string role = p.attr("role")().cast<std::string>();
        if (!role.empty()) role_->setCurrentText(QString::fromStdString(role));
        status_->setText(QString::fromStdString(p.attr("status")().cast<std::string>()));
    }, true);
}

std::vector<std::vector<std::string>> NetworkPanel::peer_table() const {
    std::vector<std::vector<std::string>> out;
    for (int r = 0; r < peers_->rowCount(); ++r) {
        std::vector<std::string> row;
        for (int c = 0; c < peers_->columnCount(); ++c)
            row.push_back(peers_->item(r, c) ? peers_->item(r, c)->text().toStdString() : "");
        out.push_back(std::move(row));
    }
    return out;
}

void NetworkPanel::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    refresh();
    refresh_timer_.start();
}

void NetworkPanel::hideEvent(QHideEvent* e) {
    refresh_timer_.stop();
    QWidget::hideEvent(e);
}

}  // namespace ofapp
