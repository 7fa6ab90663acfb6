#pragma once

#include <cstdint>
#include <functional>
#include <map>

#include <QHostAddress>
#include <QObject>

#include "robot/wifibotprotocol.h"
#include "sim/simrobots.h"

class QTcpServer;
class QTcpSocket;
class QTimer;

namespace tandem {

/**
 * @brief The simulated follower on the network: speaks the Wifibot protocol on TCP.
 *
 * One 21-byte reply per valid 9-byte command; garbage and bad CRCs are skipped as the firmware
 * does; the motors stop ~100 ms after the last valid frame. Any number of clients may connect;
 * the newest valid command from any of them drives the robot. A client that vanishes, sends
 * garbage or connects twice changes nothing for the others.
 */
class WifibotSimServer : public QObject
{
    Q_OBJECT

public:
    /** @param clock milliseconds, monotonic; default: the process's steady clock */
    explicit WifibotSimServer(
        SimRobots& robots, std::function<std::int64_t()> clock = {}, QObject* parent = nullptr);
    ~WifibotSimServer() override;

    /** @brief Listens on @p address:@p port (0: any free port); false with errorString(). */
    bool listen(const QHostAddress& address, quint16 port);
    quint16 port() const;
    QString errorString() const;

    std::uint64_t validFrames() const { return m_validFrames; }
    std::uint64_t crcErrors() const;
    int clientCount() const { return int(m_parsers.size()); }

    /** @brief The clock the robots move by, ms. */
    std::int64_t nowMs() const { return m_clock(); }

Q_SIGNALS:
    /** A valid command was applied. */
    void commandApplied(const tandem::wifibot::Command& command);

private:
    void onNewConnection();
    void onReadyRead(QTcpSocket* socket);
    void tick();

    SimRobots& m_robots;
    std::function<std::int64_t()> m_clock;
    QTcpServer* m_server = nullptr;
    QTimer* m_timer = nullptr;
    std::map<QTcpSocket*, wifibot::CommandParser> m_parsers;
    std::uint64_t m_validFrames = 0;
    std::uint64_t m_closedCrcErrors = 0;
};

} // namespace tandem
