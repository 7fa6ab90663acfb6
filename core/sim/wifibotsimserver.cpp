#include "sim/wifibotsimserver.h"

#include <chrono>

#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>

namespace tandem {

WifibotSimServer::WifibotSimServer(
    SimRobots& robots, std::function<std::int64_t()> clock, QObject* parent)
    : QObject(parent)
    , m_robots(robots)
    , m_clock(std::move(clock))
    , m_server(new QTcpServer(this))
    , m_timer(new QTimer(this))
{
    if (!m_clock) {
        m_clock = [] {
            return std::int64_t(std::chrono::duration_cast<std::chrono::milliseconds>(
                std::chrono::steady_clock::now().time_since_epoch())
                                    .count());
        };
    }
    connect(m_server, &QTcpServer::newConnection, this, &WifibotSimServer::onNewConnection);
    // The robots move on their own between commands (and the watchdog must fire without any).
    m_timer->setInterval(10);
    m_timer->setTimerType(Qt::PreciseTimer);
    connect(m_timer, &QTimer::timeout, this, &WifibotSimServer::tick);
    m_timer->start();
}

WifibotSimServer::~WifibotSimServer() = default;

bool WifibotSimServer::listen(const QHostAddress& address, quint16 port)
{
    return m_server->listen(address, port);
}

quint16 WifibotSimServer::port() const
{
    return m_server->serverPort();
}

QString WifibotSimServer::errorString() const
{
    return m_server->errorString();
}

std::uint64_t WifibotSimServer::crcErrors() const
{
    std::uint64_t n = m_closedCrcErrors;
    for (const auto& [socket, parser] : m_parsers) {
        n += parser.crcErrors();
    }
    return n;
}

void WifibotSimServer::onNewConnection()
{
    while (QTcpSocket* socket = m_server->nextPendingConnection()) {
        socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        m_parsers.emplace(socket, wifibot::CommandParser{});
        connect(socket, &QTcpSocket::readyRead, this, [this, socket] { onReadyRead(socket); });
        connect(socket, &QTcpSocket::disconnected, this, [this, socket] {
            const auto it = m_parsers.find(socket);
            if (it != m_parsers.end()) {
                m_closedCrcErrors += it->second.crcErrors();
                m_parsers.erase(it);
            }
            socket->deleteLater();
        });
    }
}

void WifibotSimServer::onReadyRead(QTcpSocket* socket)
{
    const auto it = m_parsers.find(socket);
    if (it == m_parsers.end()) {
        return;
    }
    const QByteArray data = socket->readAll();
    const auto commands = it->second.feed(
        reinterpret_cast<const std::uint8_t*>(data.constData()), size_t(data.size()));
    for (const wifibot::Command& c : commands) {
        m_robots.command(c, m_clock());
        ++m_validFrames;
        const auto reply = wifibot::encodeReply(m_robots.reply());
        socket->write(reinterpret_cast<const char*>(reply.data()), qint64(reply.size()));
        Q_EMIT commandApplied(c);
    }
}

void WifibotSimServer::tick()
{
    m_robots.advance(m_clock());
}

} // namespace tandem
