#pragma once

#include <cstdint>
#include <deque>

#include <QElapsedTimer>
#include <QTcpSocket>
#include <QTimer>

#include "robot/robotlink.h"

namespace tandem {

/**
 * @brief The link to a real Wifibot (or `tandem-cli sim-serve`) over TCP, port 15020.
 *
 * Every commandPeriodMs it sends the current command, so the firmware's 100 ms watchdog never
 * trips while the link is up. The command is a deadman's: unless setSpeeds() refreshes it within
 * deadmanMs it falls back to a stop, so a frozen caller never leaves the robot driving. Replies
 * are parsed from the byte stream with resynchronisation; frames with a bad CRC are counted and
 * dropped. The link is Connected once the robot answers, not when TCP is up: a port that accepts
 * and never replies, or replies later than replyTimeoutMs, is not a robot in reach. Without a
 * reply for replyTimeoutMs the link is Lost and reconnects, backing off from 250 ms to 4 s, and
 * stays Lost until a new connection is answered in time. The robot answers each command with one
 * reply, in order, so the link knows how old the state each reply reports is (replyLagMs()).
 * close() and the destructor send a stop frame before disconnecting.
 */
class TcpRobotLink : public RobotLink
{
    Q_OBJECT

public:
    struct Options
    {
        QString host = QStringLiteral("127.0.0.1");
        quint16 port = 15020;
        int commandPeriodMs = 50;
        int deadmanMs = 250;
        int replyTimeoutMs = 500;
        int connectTimeoutMs = 2000;
    };

    explicit TcpRobotLink(Options options, QObject* parent = nullptr);
    ~TcpRobotLink() override;

    void open() override;
    void close() override;
    void setSpeeds(int left, int right) override;
    void stop() override;
    State state() const override { return m_state; }
    QString description() const override;

    /** @brief Reply frames dropped for a bad CRC since open(). */
    std::uint64_t crcErrors() const { return m_crcErrorsBefore + m_parser.crcErrors(); }
    /** @brief Replies received since open(). */
    std::uint64_t replies() const { return m_replies; }
    /**
     * @brief How long before the latest reply arrived the command it answers was sent, in ms:
     *        the age of the odometry and speeds it reports. -1 before the first reply of the
     *        current connection.
     */
    qint64 replyLagMs() const override { return m_replyLagMs; }
    /** @brief The last socket or protocol problem, for the status bar; empty when none. */
    QString lastError() const { return m_lastError; }

private:
    void setState(State state);
    void tick();
    void send(const wifibot::Command& command);
    void onReadyRead();
    void onDisconnected();
    void scheduleReconnect();
    void onConnected();

    Options m_options;
    QTcpSocket m_socket;
    QTimer m_ticker;
    QTimer m_reconnect;
    QElapsedTimer m_sinceCommand;
    QElapsedTimer m_sinceReply;
    QElapsedTimer m_sinceConnect;
    QElapsedTimer m_clock; ///< since construction: the send times of unanswered commands
    std::deque<qint64> m_unanswered;
    wifibot::Command m_command;
    wifibot::ReplyParser m_parser;
    State m_state = State::Disconnected;
    bool m_wanted = false; ///< open() called and not closed
    int m_backoffMs = 250;
    std::uint64_t m_replies = 0;
    std::uint64_t m_crcErrorsBefore = 0; ///< of the connections before the current one
    qint64 m_replyLagMs = -1;
    QString m_lastError;
};

} // namespace tandem
