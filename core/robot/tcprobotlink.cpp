#include "robot/tcprobotlink.h"

#include <algorithm>

namespace tandem {

TcpRobotLink::TcpRobotLink(Options options, QObject* parent)
    : RobotLink(parent)
    , m_options(std::move(options))
{
    m_ticker.setInterval(m_options.commandPeriodMs);
    m_ticker.setTimerType(Qt::PreciseTimer);
    connect(&m_ticker, &QTimer::timeout, this, &TcpRobotLink::tick);
    m_reconnect.setSingleShot(true);
    connect(&m_reconnect, &QTimer::timeout, this, [this] {
        if (m_wanted && m_socket.state() == QAbstractSocket::UnconnectedState) {
            m_sinceConnect.start();
            m_socket.connectToHost(m_options.host, m_options.port);
        }
    });
    connect(&m_socket, &QTcpSocket::connected, this, &TcpRobotLink::onConnected);
    connect(&m_socket, &QTcpSocket::readyRead, this, &TcpRobotLink::onReadyRead);
    connect(&m_socket, &QTcpSocket::disconnected, this, &TcpRobotLink::onDisconnected);
    connect(&m_socket, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
        m_lastError = QStringLiteral("%1:%2: %3")
                          .arg(m_options.host)
                          .arg(m_options.port)
                          .arg(m_socket.errorString());
        if (m_socket.state() == QAbstractSocket::UnconnectedState) {
            onDisconnected();
        }
    });
    m_clock.start();
}

TcpRobotLink::~TcpRobotLink()
{
    close();
}

QString TcpRobotLink::description() const
{
    return QStringLiteral("Wifibot at %1:%2").arg(m_options.host).arg(m_options.port);
}

void TcpRobotLink::setState(State state)
{
    if (state != m_state) {
        m_state = state;
        Q_EMIT stateChanged(state);
    }
}

void TcpRobotLink::open()
{
    m_wanted = true;
    m_backoffMs = 250;
    m_command = {};
    m_replies = 0;
    m_crcErrorsBefore = 0;
    m_parser = {};
    m_sinceCommand.start();
    m_ticker.start();
    if (m_socket.state() == QAbstractSocket::UnconnectedState) {
        setState(State::Connecting);
        m_sinceConnect.start();
        m_socket.connectToHost(m_options.host, m_options.port);
    }
}

void TcpRobotLink::close()
{
    m_wanted = false;
    m_ticker.stop();
    m_reconnect.stop();
    m_command = {};
    if (m_socket.state() == QAbstractSocket::ConnectedState) {
        send(wifibot::Command{});
        m_socket.flush();
        m_socket.waitForBytesWritten(100);
    }
    m_socket.abort();
    setState(State::Disconnected);
}

void TcpRobotLink::setSpeeds(int left, int right)
{
    m_command.left = std::clamp(left, -wifibot::kMaxSpeed, wifibot::kMaxSpeed);
    m_command.right = std::clamp(right, -wifibot::kMaxSpeed, wifibot::kMaxSpeed);
    m_sinceCommand.start();
}

void TcpRobotLink::stop()
{
    m_command.left = 0;
    m_command.right = 0;
    m_sinceCommand.start();
    if (m_socket.state() == QAbstractSocket::ConnectedState) {
        send(m_command);
    }
}

void TcpRobotLink::send(const wifibot::Command& command)
{
    const auto frame = wifibot::encodeCommand(command);
    m_socket.write(reinterpret_cast<const char*>(frame.data()), qint64(frame.size()));
    // Ten seconds of commands at 50 ms: a robot that far behind has long been declared lost.
    constexpr std::size_t maxUnanswered = 200;
    if (m_unanswered.size() == maxUnanswered) {
        m_unanswered.pop_front();
    }
    m_unanswered.push_back(m_clock.elapsed());
}

void TcpRobotLink::onConnected()
{
    m_sinceReply.start();
    // A new stream: no half reply of the previous connection in front of it, nothing unanswered.
    m_crcErrorsBefore += m_parser.crcErrors();
    m_parser = {};
    m_unanswered.clear();
    m_replyLagMs = -1;
    m_socket.setSocketOption(QAbstractSocket::LowDelayOption, 1);
    tick(); // the first command at once; Connected comes with the first reply
}

void TcpRobotLink::tick()
{
    if (m_socket.state() == QAbstractSocket::ConnectingState
        && m_sinceConnect.elapsed() > m_options.connectTimeoutMs) {
        m_lastError = QStringLiteral("%1:%2: no answer to the connection")
                          .arg(m_options.host)
                          .arg(m_options.port);
        m_socket.abort();
        onDisconnected();
        return;
    }
    if (m_socket.state() != QAbstractSocket::ConnectedState) {
        return;
    }
    // The deadman: a command not refreshed in time is a stop.
    if (m_sinceCommand.elapsed() > m_options.deadmanMs) {
        m_command.left = 0;
        m_command.right = 0;
    }
    send(m_command);
    if (m_sinceReply.elapsed() > m_options.replyTimeoutMs) {
        m_lastError = QStringLiteral("%1:%2: no reply for %3 ms")
                          .arg(m_options.host)
                          .arg(m_options.port)
                          .arg(m_sinceReply.elapsed());
        m_socket.abort();
        onDisconnected();
    }
}

void TcpRobotLink::onReadyRead()
{
    const QByteArray bytes = m_socket.readAll();
    const auto replies
        = m_parser.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()), bytes.size());
    for (const wifibot::Reply& reply : replies) {
        if (!m_wanted) {
            break; // a slot closed the link
        }
        ++m_replies;
        m_sinceReply.start();
        // One reply per command, in order: this one answers the oldest unanswered command.
        if (m_unanswered.empty()) {
            m_replyLagMs = -1; // more replies than commands: the robot's age is unknown
        } else {
            m_replyLagMs = m_clock.elapsed() - m_unanswered.front();
            m_unanswered.pop_front();
        }
        if (m_state != State::Connected) {
            m_backoffMs = 250;
            setState(State::Connected);
        }
        Q_EMIT replyReceived(reply);
    }
}

void TcpRobotLink::onDisconnected()
{
    if (!m_wanted) {
        setState(State::Disconnected);
        return;
    }
    setState(
        m_state == State::Connected || m_state == State::Lost ? State::Lost : State::Connecting);
    scheduleReconnect();
}

void TcpRobotLink::scheduleReconnect()
{
    if (m_reconnect.isActive()) {
        return;
    }
    m_reconnect.start(m_backoffMs);
    m_backoffMs = std::min(m_backoffMs * 2, 4000);
}

} // namespace tandem
