#pragma once
// NetworkPanel: the Network dock. Starts and stops the app scene's network
// (address to serve, peers to dial), switches its role, accepts work or not,
// lists the peers, the filters (set / clear) and the instances discovery
// heard (connect to one); all through openflipper.net.app_panel, which the
// console may call alike. Refreshes while shown.
#include <QTimer>
#include <QWidget>
#include <functional>
#include <string>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace ofapp {

class NetworkPanel : public QWidget {
    Q_OBJECT
public:
    explicit NetworkPanel(QWidget* parent = nullptr);

    void refresh();  // the tables, the role and the status line
    // Runs fn (calls into openflipper.net.app_panel) on the GUI thread, then
    // refreshes; false (logged) on an exception.
    bool call(const std::string& what, const std::function<void()>& fn);
    // The peers table as shown (for tests).
    std::vector<std::vector<std::string>> peer_table() const;

protected:
    void showEvent(QShowEvent* e) override;
    void hideEvent(QHideEvent* e) override;

private:
    QLineEdit* serve_ = nullptr;
    QLineEdit* connect_ = nullptr;
    QLineEdit* keys_ = nullptr;
    QComboBox* role_ = nullptr;
    QCheckBox* accept_work_ = nullptr;
    QTableWidget* peers_ = nullptr;
    QTableWidget* filters_ = nullptr;
    QLineEdit* filter_peer_ = nullptr;
    QLineEdit* filter_send_ = nullptr;
    QLineEdit* filter_take_ = nullptr;
    QTableWidget* heard_ = nullptr;
    QLabel* status_ = nullptr;
    QTimer refresh_timer_;
};

}  // namespace ofapp
