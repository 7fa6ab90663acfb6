#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTest>
#include <QTimer>

#include "robot/tcprobotlink.h"

using namespace tandem;
using namespace tandem::wifibot;

namespace {

/**
 * A stand-in robot on loopback: records every command frame and answers each one, at once or
 * replyDelayMs late (on the connection the command came in on).
 */
class FakeRobot : public QObject
{
public:
    FakeRobot()
    {
        QVERIFY(m_server.listen(QHostAddress::LocalHost));
        connect(&m_server, &QTcpServer::newConnection, this, [this] {
            QTcpSocket* client = m_server.nextPendingConnection();
            m_client = client;
            ++connections;
            connect(client, &QTcpSocket::readyRead, this, [this, client] {
                const QByteArray bytes = client->readAll();
                for (const Command& c : m_parser.feed(
                         reinterpret_cast<const std::uint8_t*>(bytes.constData()), bytes.size())) {
                    commands.push_back({m_clock.elapsed(), c});
                    if (answer) {
                        Reply r;
                        r.leftSpeed = std::int16_t(c.left);
                        r.rightSpeed = std::int16_t(c.right);
                        r.batteryDeciVolts = 121;
                        auto frame = encodeReply(r);
                        if (corruptNext) {
                            frame[5] ^= 0x40; // a flipped bit: the CRC no longer matches
                            corruptNext = false;
                        }
                        const QByteArray reply(reinterpret_cast<const char*>(frame.data()), 21);
                        if (replyDelayMs == 0) {
                            client->write(reply);
                        } else {
                            // A precise timer never fires early: the reply is at least this late.
                            QTimer::singleShot(
                                replyDelayMs, Qt::PreciseTimer, client, [client, reply] {
                                    if (client->state() == QAbstractSocket::ConnectedState) {
                                        client->write(reply);
                                    }
                                });
                        }
                    }
                }
            });
        });
        m_clock.start();
    }
    quint16 port() const { return m_server.serverPort(); }
    void hangUp()
    {
        if (m_client) {
            m_client->abort();
        }
    }

    struct Received
    {
        qint64 ms;
        Command command;
    };
    std::vector<Received> commands;
    bool answer = true;
    bool corruptNext = false;
    int replyDelayMs = 0;
    int connections = 0;

private:
    QTcpServer m_server;
    QTcpSocket* m_client = nullptr;
    CommandParser m_parser;
    QElapsedTimer m_clock;
};

TcpRobotLink::Options optionsFor(const FakeRobot& robot)
{
    TcpRobotLink::Options o;
    o.port = robot.port();
    return o;
}

} // namespace

class TestTcpRobotLink : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void sendsEveryPeriodAndTheDeadmanStops()
    {
        FakeRobot robot;
        TcpRobotLink link(optionsFor(robot));
        QSignalSpy replies(&link, &RobotLink::replyReceived);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 3000);
        robot.commands.clear();
        link.setSpeeds(120, -80);
        // Frames repeat while the command is fresh (more than one), then the deadman stops.
        QTRY_VERIFY_WITH_TIMEOUT(robot.commands.size() >= 2, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(
            !robot.commands.empty() && robot.commands.back().command.left == 0, 3000);
        QCOMPARE(robot.commands.front().command.left, 120);
        QCOMPARE(robot.commands.front().command.right, -80);
        const qint64 first = robot.commands.front().ms;
        for (const auto& r : robot.commands) {
            if (r.ms - first > 350) {
                QCOMPARE(r.command.left, 0); // the deadman (250 ms) has expired
                QCOMPARE(r.command.right, 0);
            }
        }
        QCOMPARE(robot.commands.back().command.left, 0);
        QVERIFY(replies.count() >= 2);
        QCOMPARE(link.crcErrors(), 0u);
    }

    void refreshedCommandsKeepDriving()
    {
        FakeRobot robot;
        TcpRobotLink link(optionsFor(robot));
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 3000);
        for (int i = 0; i < 6; ++i) {
            link.setSpeeds(50, 50);
            QTest::qWait(100);
        }
        QCOMPARE(robot.commands.back().command.left, 50);
        // close() sends a stop frame before it hangs up.
        link.close();
        QTRY_VERIFY_WITH_TIMEOUT(robot.commands.back().command.left == 0, 2000);
        QCOMPARE(robot.commands.back().command.right, 0);
        QCOMPARE(link.state(), RobotLink::State::Disconnected);
    }

    void corruptRepliesAreCountedAndSurvived()
    {
        FakeRobot robot;
        TcpRobotLink link(optionsFor(robot));
        QSignalSpy replies(&link, &RobotLink::replyReceived);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 3000);
        QTest::qWait(120);
        robot.corruptNext = true;
        const int before = int(replies.count());
        QTRY_COMPARE_WITH_TIMEOUT(link.crcErrors(), 1u, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(replies.count() >= before + 3, 3000); // resynchronised
        QCOMPARE(link.state(), RobotLink::State::Connected);
    }

    void silenceIsALostLinkThatReconnects()
    {
        FakeRobot robot;
        TcpRobotLink link(optionsFor(robot));
        QSignalSpy states(&link, &RobotLink::stateChanged);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 3000);
        robot.answer = false; // the robot stops answering
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Lost, 3000);
        QVERIFY(!link.lastError().isEmpty());
        robot.answer = true;
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 5000);
        // A hang-up is lost, then regained too.
        robot.hangUp();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Lost, 3000);
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 5000);
    }

    void slowRepliesWithinTheTimeoutKeepTheLinkUp()
    {
        FakeRobot robot;
        robot.replyDelayMs = 250; // a robot on a bad radio: every reply a quarter second late
        TcpRobotLink::Options o = optionsFor(robot);
        o.replyTimeoutMs = 1000; // 750 ms to spare over the delay, for a loaded machine
        TcpRobotLink link(o);
        QSignalSpy states(&link, &RobotLink::stateChanged);
        QSignalSpy replies(&link, &RobotLink::replyReceived);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 3000);
        for (int i = 0; i < 10; ++i) {
            link.setSpeeds(100, -100);
            QTest::qWait(100);
        }
        QTRY_VERIFY_WITH_TIMEOUT(
            replies.count() > 0 && replies.last().at(0).value<Reply>().leftSpeed == 100, 3000);
        // Up all along, and the state each reply reports is known to be at least that old.
        QCOMPARE(link.state(), RobotLink::State::Connected);
        QVERIFY(states.count() >= 2);
        QCOMPARE(states.at(0).at(0).value<RobotLink::State>(), RobotLink::State::Connecting);
        QCOMPARE(states.at(1).at(0).value<RobotLink::State>(), RobotLink::State::Connected);
        for (const QList<QVariant>& s : states) {
            QVERIFY(s.at(0).value<RobotLink::State>() != RobotLink::State::Lost);
        }
        QVERIFY2(link.replyLagMs() >= 250, qPrintable(QString::number(link.replyLagMs())));
        QCOMPARE(link.crcErrors(), 0u);
        QVERIFY(link.lastError().isEmpty());

        // The deadman stops the robot although its replies lag behind.
        QTRY_VERIFY_WITH_TIMEOUT(robot.commands.back().command.left == 0, 3000);
        QCOMPARE(robot.commands.back().command.right, 0);
        QCOMPARE(link.state(), RobotLink::State::Connected);
        // Driving again, then close(): the last frame the robot gets is a stop.
        link.setSpeeds(60, 60);
        QTRY_VERIFY_WITH_TIMEOUT(robot.commands.back().command.left == 60, 3000);
        link.setSpeeds(60, 60);
        link.close();
        QTRY_VERIFY_WITH_TIMEOUT(robot.commands.back().command.left == 0, 2000);
        QCOMPARE(robot.commands.back().command.right, 0);
        QCOMPARE(link.state(), RobotLink::State::Disconnected);
    }

    void repliesLaterThanTheTimeoutAreALostLink()
    {
        FakeRobot robot;
        TcpRobotLink link(optionsFor(robot)); // reply timeout 500 ms
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 3000);
        link.setSpeeds(80, 80);
        robot.replyDelayMs = 1500; // three times the link's timeout
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Lost, 3000);
        QVERIFY2(
            link.lastError().contains(QStringLiteral("no reply")), qPrintable(link.lastError()));

        // It keeps reconnecting, and a connection answered too late is no robot in reach: the
        // link stays Lost instead of flapping back to Connected.
        QSignalSpy states(&link, &RobotLink::stateChanged);
        const int connections = robot.connections;
        QTRY_VERIFY_WITH_TIMEOUT(robot.connections >= connections + 2, 10000);
        QCOMPARE(link.state(), RobotLink::State::Lost);
        QCOMPARE(states.count(), 0);
        // The command was not refreshed: what the robot got last is a stop.
        QCOMPARE(robot.commands.back().command.left, 0);
        QCOMPARE(robot.commands.back().command.right, 0);

        // Prompt again: the next connection is answered in time and the link is back.
        robot.replyDelayMs = 0;
        QTRY_COMPARE_WITH_TIMEOUT(link.state(), RobotLink::State::Connected, 10000);
        QCOMPARE(states.count(), 1);
        QVERIFY(link.replies() > 0);
        QCOMPARE(link.crcErrors(), 0u);
    }

    void nobodyThereIsReported()
    {
        QTcpServer probe;
        QVERIFY(probe.listen(QHostAddress::LocalHost));
        TcpRobotLink::Options o;
        o.port = probe.serverPort();
        probe.close(); // a port where nobody listens
        TcpRobotLink link(o);
        link.open();
        QTRY_VERIFY_WITH_TIMEOUT(!link.lastError().isEmpty(), 3000);
        QVERIFY(link.lastError().contains(QString::number(o.port)));
        QVERIFY(link.state() != RobotLink::State::Connected);
    }
};

QTEST_GUILESS_MAIN(TestTcpRobotLink)
#include "testtcprobotlink.moc"
