#include "sim/mjpegserver.h"

#include <QTcpServer>
#include <QTcpSocket>

namespace tandem {

namespace {

/** A viewer further behind than this many bytes skips the next frames. */
constexpr qint64 kMaxBacklogBytes = 1 << 20;

} // namespace

MjpegServer::MjpegServer(QObject* parent)
    : QObject(parent)
    , m_server(new QTcpServer(this))
{
    connect(m_server, &QTcpServer::newConnection, this, &MjpegServer::onNewConnection);
}

MjpegServer::~MjpegServer() = default;

bool MjpegServer::listen(const QHostAddress& address, quint16 port)
{
    return m_server->listen(address, port);
}

quint16 MjpegServer::port() const
{
    return m_server->serverPort();
}

QString MjpegServer::errorString() const
{
    return m_server->errorString();
}

void MjpegServer::onNewConnection()
{
    while (QTcpSocket* socket = m_server->nextPendingConnection()) {
        connect(socket, &QTcpSocket::readyRead, this, [this, socket] { onRequest(socket); });
        connect(socket, &QTcpSocket::disconnected, this, [this, socket] {
            m_viewers.removeAll(socket);
            socket->deleteLater();
        });
    }
}

void MjpegServer::onRequest(QTcpSocket* socket)
{
    if (m_viewers.contains(socket)) {
        socket->readAll(); // a viewer has nothing more to say
        return;
    }
    // Wait for the end of the request's header.
    const QByteArray head = socket->peek(8192);
    if (!head.contains("\r\n\r\n") && !head.contains("\n\n")) {
        if (head.size() >= 8192) {
            socket->write("HTTP/1.0 431 Request Header Fields Too Large\r\n\r\n");
            socket->disconnectFromHost();
        }
        return;
    }
    socket->readAll();
    const QList<QByteArray> requestLine = head.left(head.indexOf('\n')).trimmed().split(' ');
    const QByteArray path = requestLine.size() >= 2 ? requestLine[1] : QByteArray();
    if (requestLine.value(0) != "GET") {
        socket->write("HTTP/1.0 405 Method Not Allowed\r\nAllow: GET\r\n\r\n");
        socket->disconnectFromHost();
    } else if (path.startsWith("/?action=stream")) {
        socket->write(QByteArray("HTTP/1.0 200 OK\r\n"
                                 "Server: Tandem simulated camera\r\n"
                                 "Cache-Control: no-cache\r\n"
                                 "Pragma: no-cache\r\n"
                                 "Content-Type: multipart/x-mixed-replace;boundary=")
            + boundary + "\r\n\r\n");
        m_viewers.append(socket);
        if (!m_latest.isEmpty()) {
            sendPart(socket, m_latest);
        }
    } else if (path.startsWith("/?action=snapshot")) {
        if (m_latest.isEmpty()) {
            socket->write("HTTP/1.0 503 Service Unavailable\r\n\r\nno frame yet\r\n");
        } else {
            socket->write("HTTP/1.0 200 OK\r\nContent-Type: image/jpeg\r\nContent-Length: "
                + QByteArray::number(m_latest.size()) + "\r\n\r\n" + m_latest);
        }
        socket->disconnectFromHost();
    } else {
        socket->write("HTTP/1.0 404 Not Found\r\nContent-Type: text/plain\r\n\r\n"
                      "Try /?action=stream or /?action=snapshot\r\n");
        socket->disconnectFromHost();
    }
}

void MjpegServer::sendPart(QTcpSocket* socket, const QByteArray& jpeg)
{
    socket->write(QByteArray("--") + boundary + "\r\nContent-Type: image/jpeg\r\nContent-Length: "
        + QByteArray::number(jpeg.size()) + "\r\n\r\n" + jpeg + "\r\n");
    ++m_sent;
}

void MjpegServer::publish(const QByteArray& jpeg)
{
    m_latest = jpeg;
    for (QTcpSocket* viewer : std::as_const(m_viewers)) {
        if (viewer->bytesToWrite() > kMaxBacklogBytes) {
            ++m_skipped;
            continue;
        }
        sendPart(viewer, jpeg);
    }
}

} // namespace tandem
