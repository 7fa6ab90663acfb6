#include "robotconnection.h"

#include <algorithm>

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include "appsettings.h"
#include "connectdialog.h"

namespace tandem {

namespace {

const QString hostKey = QString::fromLatin1(appsettings::kRobotHost);
const QString portKey = QString::fromLatin1(appsettings::kRobotPort);

} // namespace

RobotConnection::RobotConnection(QMainWindow* window)
    : QObject(window)
    , m_window(window)
{
    m_panel = new TeleopPanel(window);
    m_dock = new QDockWidget(tr("Teleoperation"), window);
    m_dock->setObjectName(QStringLiteral("teleopDock"));
    m_dock->setWidget(m_panel);
    // Beside the Neighbours plot, leaving it most of the width.
    window->addDockWidget(Qt::BottomDockWidgetArea, m_dock);
    // (once the window is laid out: before, resizeDocks() does not hold), on the first start
    // only: later ones restore the user's layout
    QTimer::singleShot(0, this, [this] {
        if (QSettings().contains(QString::fromLatin1(appsettings::kState))) {
            return;
        }
        QList<QDockWidget*> docks;
        QList<int> widths;
        const int mine = std::max(
            m_panel->minimumSizeHint().width(), m_panel->fontMetrics().averageCharWidth() * 85);
        for (QDockWidget* dock : m_window->findChildren<QDockWidget*>()) {
            if (dock != m_dock && m_window->dockWidgetArea(dock) == Qt::BottomDockWidgetArea) {
                docks << dock;
                widths << std::max(0, m_window->width() - mine);
            }
        }
        docks << m_dock;
        widths << mine;
        m_window->resizeDocks(docks, widths, Qt::Horizontal);
    });

    m_menu = window->menuBar()->addMenu(tr("&Robot"));
    QAction* connectAction
        = m_menu->addAction(tr("&Connect to Wifibot..."), this, &RobotConnection::chooseAndConnect);
    connectAction->setToolTip(tr("Connect to a Wifibot or to tandem-cli sim-serve over TCP"));
    m_disconnect = m_menu->addAction(tr("&Disconnect"), this, &RobotConnection::disconnectRobot);
    m_disconnect->setEnabled(false);
    m_menu->addSeparator();
    m_menu->addAction(m_dock->toggleViewAction());

    m_status = new QLabel(window);
    window->statusBar()->addPermanentWidget(m_status);
    showState();
}

RobotConnection::~RobotConnection()
{
    disconnectRobot();
}

void RobotConnection::connectTo(const TcpRobotLink::Options& options)
{
    disconnectRobot();
    m_link = new TcpRobotLink(options, this);
    connect(m_link, &RobotLink::stateChanged, this, &RobotConnection::showState);
    m_panel->setLink(m_link);
    m_disconnect->setEnabled(true);
    m_link->open();
    showState();
}

void RobotConnection::disconnectRobot()
{
    if (!m_link) {
        return;
    }
    TcpRobotLink* link = m_link;
    m_link = nullptr;
    disconnect(link, nullptr, this, nullptr);
    if (m_panel) {
        m_panel->setLink(nullptr); // stops it
    }
    link->stop();
    link->close(); // a stop frame, then the hang-up
    link->deleteLater();
    m_disconnect->setEnabled(false);
    showState();
}

void RobotConnection::chooseAndConnect()
{
    QSettings settings;
    TcpRobotLink::Options options;
    options.host = settings.value(hostKey, options.host).toString();
    options.port = quint16(settings.value(portKey, options.port).toUInt());
    ConnectDialog dialog(m_window);
    dialog.setOptions(options);
    if (dialog.exec() != QDialog::Accepted) {
        return;
    }
    options = dialog.options();
    settings.setValue(hostKey, options.host);
    settings.setValue(portKey, options.port);
    connectTo(options);
    m_dock->show();
    m_dock->raise();
}

void RobotConnection::showState()
{
    if (!m_link) {
        m_status->setText(tr("No robot"));
        m_status->setToolTip(tr("Robot > Connect to Wifibot..."));
        return;
    }
    m_status->setText(
        tr("%1: %2").arg(m_link->description(), TeleopPanel::stateName(m_link->state())));
    m_status->setToolTip(m_link->lastError());
}

} // namespace tandem
