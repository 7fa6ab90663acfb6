#pragma once

#include <QByteArray>
#include <QHostAddress>
#include <QList>
#include <QObject>

class QTcpServer;
class QTcpSocket;

namespace tandem {

/**
 * @brief Serves JPEG frames over HTTP the way mjpg-streamer does.
 *
 * `GET /?action=stream`: `multipart/x-mixed-replace`, one part per published frame, to every
 * viewer at once; `GET /?action=snapshot`: the newest frame as one `image/jpeg`; anything else:
 * 404. A viewer that cannot keep up skips frames (the newest wins; nothing queues up), one that
 * vanishes is dropped.
 */
class MjpegServer : public QObject
{
    Q_OBJECT

public:
    explicit MjpegServer(QObject* parent = nullptr);
    ~MjpegServer() override;

    bool listen(const QHostAddress& address, quint16 port);
    quint16 port() const;
    QString errorString() const;

    /** @brief Sends @p jpeg to every stream viewer and keeps it for snapshots. */
    void publish(const QByteArray& jpeg);

    int viewerCount() const { return int(m_viewers.size()); }
    /** @brief Frames sent, summed over viewers; frames skipped for slow viewers. */
    quint64 framesSent() const { return m_sent; }
    quint64 framesSkipped() const { return m_skipped; }

    static constexpr const char* boundary = "tandemframe";

private:
    void onNewConnection();
    void onRequest(QTcpSocket* socket);
    void sendPart(QTcpSocket* socket, const QByteArray& jpeg);

    QTcpServer* m_server = nullptr;
    QList<QTcpSocket*> m_viewers;
    QByteArray m_latest;
    quint64 m_sent = 0;
    quint64 m_skipped = 0;
};

} // namespace tandem
