#include <future>

#include <opencv2/videoio.hpp>

#include <QSignalSpy>
#include <QTcpSocket>
#include <QTest>

#include "robot/wifibotprotocol.h"
#include "sim/mjpegserver.h"
#include "sim/simcamerastreamer.h"
#include "sim/simrobots.h"
#include "sim/wifibotsimserver.h"

using namespace tandem;
using namespace tandem::wifibot;

namespace {

QByteArray frameOf(const Command& c)
{
    const auto f = encodeCommand(c);
    return QByteArray(reinterpret_cast<const char*>(f.data()), qsizetype(f.size()));
}

/** Reads replies from @p socket until @p count arrived or @p timeoutMs passed. */
std::vector<Reply> readReplies(
    QTcpSocket& socket, ReplyParser& parser, size_t count, int timeoutMs = 3000)
{
    std::vector<Reply> replies;
    QElapsedTimer timer;
    timer.start();
    while (replies.size() < count && timer.elapsed() < timeoutMs) {
        if (socket.bytesAvailable() == 0) {
            socket.waitForReadyRead(50);
        }
        const QByteArray data = socket.readAll();
        const auto got = parser.feed(
            reinterpret_cast<const std::uint8_t*>(data.constData()), size_t(data.size()));
        replies.insert(replies.end(), got.begin(), got.end());
        QCoreApplication::processEvents();
    }
    return replies;
}

SimRobots::Options stillLeader()
{
    SimRobots::Options o;
    o.leaderMoves = false;
    o.encoderNoiseTicks = 0;
    return o;
}

} // namespace

class TestSimServer : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void watchdogWithAControllableClock()
    {
        SimRobots robots(stillLeader());
        robots.advance(0);
        QVERIFY(robots.stoppedByWatchdog());
        robots.command({100, 100}, 0);
        robots.advance(90);
        QVERIFY(!robots.stoppedByWatchdog());
        QCOMPARE(int(robots.reply().leftSpeed), 100);
        // 100 ticks per 50 ms for 90 ms: 180 ticks.
        QCOMPARE(robots.reply().leftOdometry, 180);
        robots.advance(100);
        QVERIFY(!robots.stoppedByWatchdog()); // exactly 100 ms: still running
        robots.advance(150);
        QVERIFY(robots.stoppedByWatchdog());
        const std::int32_t stoppedAt = robots.reply().leftOdometry;
        QVERIFY(stoppedAt >= 200 && stoppedAt <= 220);
        QCOMPARE(int(robots.reply().leftSpeed), 0);
        robots.advance(1000);
        QCOMPARE(robots.reply().leftOdometry, stoppedAt); // it stays stopped
        robots.command({-50, 50}, 1000);
        robots.advance(1050);
        QCOMPARE(robots.reply().leftOdometry, stoppedAt - 50);
        QCOMPARE(robots.reply().rightOdometry, stoppedAt + 50);
    }

    void protocolOverLoopback()
    {
        SimRobots robots(stillLeader());
        WifibotSimServer server(robots);
        QVERIFY2(server.listen(QHostAddress::LocalHost, 0), qPrintable(server.errorString()));
        QTcpSocket client;
        client.connectToHost(QHostAddress::LocalHost, server.port());
        QVERIFY(client.waitForConnected(3000));
        ReplyParser parser;

        // Garbage first, then valid frames: one reply per valid frame, none for the garbage.
        client.write(QByteArray("\x00\x13garbage\xff", 10));
        for (int i = 0; i < 10; ++i) {
            client.write(frameOf({120, 120}));
            client.flush();
            QTest::qWait(50);
        }
        auto replies = readReplies(client, parser, 10);
        QCOMPARE(int(replies.size()), 10);
        QVERIFY(replies.back().leftOdometry > replies.front().leftOdometry);
        QCOMPARE(int(replies.back().leftSpeed), 120);
        QCOMPARE(int(replies.back().batteryDeciVolts), 121);
        QCOMPARE(parser.crcErrors(), std::uint64_t(0));

        // A frame with a bad CRC gets no reply and is counted.
        QByteArray bad = frameOf({10, 10});
        bad[3] = char(bad[3] ^ 0x20);
        client.write(bad);
        client.write(frameOf({0, 0}));
        replies = readReplies(client, parser, 1);
        QCOMPARE(int(replies.size()), 1);
        QVERIFY(server.crcErrors() >= 1);
        QCOMPARE(server.validFrames(), std::uint64_t(11));
    }

    void stopsWhenTheClientGoesQuiet()
    {
        SimRobots robots(stillLeader());
        WifibotSimServer server(robots);
        QVERIFY(server.listen(QHostAddress::LocalHost, 0));
        auto client = std::make_unique<QTcpSocket>();
        client->connectToHost(QHostAddress::LocalHost, server.port());
        QVERIFY(client->waitForConnected(3000));
        client->write(frameOf({200, 200}));
        client->flush();
        QTRY_VERIFY_WITH_TIMEOUT(!robots.stoppedByWatchdog(), 2000);
        // The client vanishes mid-frame: the server carries on, the robot stops.
        client->write(frameOf({200, 200}).left(4));
        client->flush();
        client->abort();
        client.reset();
        QTRY_VERIFY_WITH_TIMEOUT(robots.stoppedByWatchdog(), 2000);
        QTRY_COMPARE_WITH_TIMEOUT(server.clientCount(), 0, 2000);

        // Two clients at once, both answered.
        QTcpSocket a;
        QTcpSocket b;
        a.connectToHost(QHostAddress::LocalHost, server.port());
        b.connectToHost(QHostAddress::LocalHost, server.port());
        QVERIFY(a.waitForConnected(3000) && b.waitForConnected(3000));
        a.write(frameOf({30, 30}));
        b.write(frameOf({-30, -30}));
        ReplyParser pa;
        ReplyParser pb;
        QCOMPARE(int(readReplies(a, pa, 1).size()), 1);
        QCOMPARE(int(readReplies(b, pb, 1).size()), 1);
    }

    void mjpegReadByVideoCapture()
    {
        SimRobots robots;
        WifibotSimServer protocol(robots); // its timer moves the robots' clock
        MjpegServer camera;
        QVERIFY(camera.listen(QHostAddress::LocalHost, 0));
        SimCameraStreamer streamer(robots, 4);
        streamer.setDelayMs(100);
        connect(&streamer, &SimCameraStreamer::frameReady, &camera,
            [&camera](const QByteArray& jpeg, qint64) { camera.publish(jpeg); });
        streamer.start();

        // Two viewers at once, each on its own thread (VideoCapture blocks).
        const std::string url
            = "http://127.0.0.1:" + std::to_string(camera.port()) + "/?action=stream";
        auto viewer = [url] {
            cv::VideoCapture capture(url, cv::CAP_FFMPEG);
            cv::Mat frame;
            int frames = 0;
            cv::Size size;
            for (int i = 0; i < 5 && capture.isOpened() && capture.read(frame); ++i) {
                ++frames;
                size = frame.size();
            }
            return std::make_pair(frames, size);
        };
        auto one = std::async(std::launch::async, viewer);
        auto two = std::async(std::launch::async, viewer);
        QTRY_VERIFY_WITH_TIMEOUT(one.wait_for(std::chrono::seconds(0)) == std::future_status::ready
                && two.wait_for(std::chrono::seconds(0)) == std::future_status::ready,
            60000);
        const auto [framesOne, sizeOne] = one.get();
        const auto [framesTwo, sizeTwo] = two.get();
        QCOMPARE(framesOne, 5);
        QCOMPARE(framesTwo, 5);
        QCOMPARE(sizeOne, cv::Size(640, 480));
        QVERIFY(camera.framesSent() >= 10);
        streamer.stop();
    }

    void httpErrorsAndSnapshot()
    {
        MjpegServer camera;
        QVERIFY(camera.listen(QHostAddress::LocalHost, 0));
        auto get = [&](const QByteArray& request) {
            QTcpSocket s;
            s.connectToHost(QHostAddress::LocalHost, camera.port());
            if (!s.waitForConnected(3000)) {
                return QByteArray();
            }
            s.write(request);
            QByteArray reply;
            QElapsedTimer t;
            t.start();
            while (s.state() == QAbstractSocket::ConnectedState && t.elapsed() < 3000) {
                QCoreApplication::processEvents();
                s.waitForReadyRead(20);
                reply += s.readAll();
            }
            return reply + s.readAll();
        };
        QVERIFY(get("GET /?action=snapshot HTTP/1.0\r\n\r\n").startsWith("HTTP/1.0 503"));
        camera.publish(QByteArray("\xff\xd8 not really a jpeg \xff\xd9"));
        const QByteArray snap = get("GET /?action=snapshot HTTP/1.0\r\n\r\n");
        QVERIFY(snap.startsWith("HTTP/1.0 200 OK"));
        QVERIFY(snap.contains("Content-Type: image/jpeg"));
        QVERIFY(snap.endsWith("not really a jpeg \xff\xd9"));
        QVERIFY(get("GET /index.html HTTP/1.0\r\n\r\n").startsWith("HTTP/1.0 404"));
        QVERIFY(get("POST /?action=stream HTTP/1.0\r\n\r\n").startsWith("HTTP/1.0 405"));
    }
};

QTEST_GUILESS_MAIN(TestSimServer)
#include "testsimserver.moc"
