#pragma once
// DevicesPanel: the Devices dock. Lists the device kinds, the devices found
// on this machine and the open ones (state, counters); shows the window's
// device mapping (openflipper.devices.app_panel) with load / save, adding a
// binding as JSON, removing one, and starting it on the window's view.
// While a mapping runs, a timer advances its speed-controlled actions.
#include <QTimer>
#include <QWidget>
#include <string>
#include <vector>

class QLabel;
class QLineEdit;
class QTableWidget;
class QTreeWidget;

namespace ofapp {

class DevicesPanel : public QWidget {
    Q_OBJECT
public:
    explicit DevicesPanel(QWidget* parent = nullptr);

    void refresh();  // both lists and the status line
    // Runs openflipper.devices.app_panel.<fn>(args...) on the GUI thread; false (logged) on an exception.
    bool call(const char* fn, const QString& arg = QString(), int index = -1);

protected:
    void showEvent(QShowEvent* e) override;
    void hideEvent(QHideEvent* e) override;

private:
    void refresh_devices();
    void refresh_bindings();
    void tick();

    QTreeWidget* devices_ = nullptr;
    QTableWidget* bindings_ = nullptr;
    QLineEdit* new_binding_ = nullptr;
    QLabel* status_ = nullptr;
    QTimer tick_timer_, refresh_timer_;
    std::vector<std::vector<std::string>> shown_bindings_;
};

}  // namespace ofapp
