#pragma once

#include <QObject>
#include <QPointer>

#include "robot/tcprobotlink.h"
#include "teleoppanel.h"

class QAction;
class QDockWidget;
class QLabel;
class QMainWindow;
class QMenu;

namespace tandem {

/**
 * @brief The main window's robot: the Robot menu (Connect to Wifibot..., Disconnect), the
 *        Teleoperation dock and the status bar's link label, over one TcpRobotLink at a time.
 *
 * The host and port last connected to are remembered in QSettings. Disconnecting, connecting
 * elsewhere and the window closing stop the robot before the link goes.
 */
class RobotConnection : public QObject
{
    Q_OBJECT

public:
    /** @brief Adds the menu, the dock and the status label to @p window. */
    explicit RobotConnection(QMainWindow* window);
    ~RobotConnection() override;

    /** @brief Connects to the Wifibot @p options name, replacing (and stopping) the current. */
    void connectTo(const TcpRobotLink::Options& options);
    /** @brief Stops the robot and disconnects. */
    void disconnectRobot();

    /** @brief The current link; nullptr when disconnected. */
    TcpRobotLink* link() const { return m_link; }
    TeleopPanel* panel() const { return m_panel; }
    QDockWidget* dock() const { return m_dock; }
    QMenu* menu() const { return m_menu; }
    QLabel* statusLabel() const { return m_status; }

private:
    void chooseAndConnect();
    void showState();

    QMainWindow* m_window;
    TcpRobotLink* m_link = nullptr;
    QPointer<TeleopPanel> m_panel;
    QDockWidget* m_dock = nullptr;
    QMenu* m_menu = nullptr;
    QAction* m_disconnect = nullptr;
    QLabel* m_status = nullptr;
};

} // namespace tandem
