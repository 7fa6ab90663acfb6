#include <csignal>
#include <vector>

#include <QElapsedTimer>
#include <QProcess>
#include <QRegularExpression>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTest>

#include "robot/wifibotprotocol.h"
#include "testsupport.h"

using namespace tandem;

class TestCliDrive : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void drivesTheSimulatedRobotAndStops()
    {
        // The simulated follower's server on a free port, then the command against it.
        QProcess server;
        const test::SimServePorts ports
            = test::startSimServe(server, QStringLiteral(TANDEM_CLI), 8);
        QVERIFY2(ports.protocol != 0, ports.banner.constData());

        const test::ProcessRun r = test::runProcess(QStringLiteral(TANDEM_CLI),
            {QStringLiteral("drive"), QStringLiteral("--host"), QStringLiteral("127.0.0.1"),
                QStringLiteral("--port"), QString::number(ports.protocol), QStringLiteral("--left"),
                QStringLiteral("100"), QStringLiteral("--right"), QStringLiteral("-100"),
                QStringLiteral("--duration"), QStringLiteral("2.5")},
            30000);
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        // A line a second with odometry and battery; turning on the spot, the wheels count
        // opposite ways.
        static const QRegularExpression odometry(
            QStringLiteral("odometry left=(-?\\d+) right=(-?\\d+) speed left=(-?\\d+) "
                           "right=(-?\\d+) battery=([0-9.]+) V"));
        auto it = odometry.globalMatch(r.out);
        int lines = 0;
        int lastLeft = 0;
        while (it.hasNext()) {
            const auto l = it.next();
            QVERIFY(l.captured(1).toInt() > lastLeft);
            QVERIFY(l.captured(2).toInt() < 0);
            QVERIFY(l.captured(5).toDouble() > 10.0);
            lastLeft = l.captured(1).toInt();
            ++lines;
        }
        QVERIFY2(lines >= 2, qPrintable(r.out));
        static const QRegularExpression stopped(
            QStringLiteral("stopped: replies=(\\d+) crc_errors=0"));
        const auto s = stopped.match(r.out);
        QVERIFY2(s.hasMatch(), qPrintable(r.out));
        QVERIFY(s.captured(1).toInt() > 0); // the robot answered (one reply per frame)
        server.kill();
        server.waitForFinished();
    }

    void interruptStopsTheRobot_data()
    {
        QTest::addColumn<int>("signal");
        QTest::addColumn<QString>("name");
        QTest::newRow("Ctrl-C") << int(SIGINT) << QStringLiteral("SIGINT");
        QTest::newRow("kill") << int(SIGTERM) << QStringLiteral("SIGTERM");
    }

    void interruptStopsTheRobot()
    {
        QFETCH(int, signal);
        QFETCH(QString, name);
        // A robot in this process that records every command and answers each. (sim-serve's
        // motors stop 100 ms after the last frame whatever it was, so reading its wheel speeds
        // back could not tell a stop frame from a client that just died.)
        std::vector<wifibot::Command> commands;
        wifibot::CommandParser parser;
        bool hungUp = false;
        QTcpServer robot; // after what its sockets' slots use: it and they go first
        QVERIFY(robot.listen(QHostAddress::LocalHost));
        connect(&robot, &QTcpServer::newConnection, this, [&] {
            QTcpSocket* client = robot.nextPendingConnection();
            connect(client, &QTcpSocket::disconnected, this, [&] { hungUp = true; });
            connect(client, &QTcpSocket::readyRead, this, [&, client] {
                const QByteArray bytes = client->readAll();
                for (const wifibot::Command& c : parser.feed(
                         reinterpret_cast<const std::uint8_t*>(bytes.constData()), bytes.size())) {
                    commands.push_back(c);
                    wifibot::Reply r;
                    r.leftSpeed = std::int16_t(c.left);
                    r.rightSpeed = std::int16_t(c.right);
                    r.leftOdometry = r.rightOdometry = std::int32_t(commands.size() * 100);
                    r.batteryDeciVolts = 121;
                    const auto frame = wifibot::encodeReply(r);
                    client->write(
                        reinterpret_cast<const char*>(frame.data()), qint64(frame.size()));
                }
            });
        });

        QProcess drive;
        drive.start(QStringLiteral(TANDEM_CLI),
            {QStringLiteral("drive"), QStringLiteral("--host"), QStringLiteral("127.0.0.1"),
                QStringLiteral("--port"), QString::number(robot.serverPort()),
                QStringLiteral("--left"), QStringLiteral("100"), QStringLiteral("--right"),
                QStringLiteral("100"), QStringLiteral("--duration"), QStringLiteral("30")});
        QVERIFY(drive.waitForStarted());
        QByteArray output;
        QElapsedTimer waited;
        waited.start();
        while (!output.contains("odometry left=") && waited.elapsed() < 20000
            && drive.state() == QProcess::Running) {
            QTest::qWait(50);
            output += drive.readAllStandardOutput();
        }
        QVERIFY2(output.contains("odometry left="), output.constData());
        QVERIFY(!commands.empty());
        QCOMPARE(commands.back().left, 100); // driving

        QCOMPARE(::kill(pid_t(drive.processId()), signal), 0);
        QTRY_COMPARE_WITH_TIMEOUT(drive.state(), QProcess::NotRunning, 10000);
        output += drive.readAllStandardOutput();
        const QString text = QString::fromUtf8(output);
        QCOMPARE(drive.exitStatus(), QProcess::NormalExit); // it handled the signal, not died
        QCOMPARE(drive.exitCode(), 128 + signal);
        QVERIFY2(text.contains(QStringLiteral("interrupted by ") + name), qPrintable(text));
        static const QRegularExpression stopped(
            QStringLiteral("stopped: replies=(\\d+) crc_errors=0\n"));
        const auto m = stopped.match(text);
        QVERIFY2(m.hasMatch(), qPrintable(text));
        QVERIFY(m.captured(1).toInt() > 0);
        // The last frame before the hang-up is a stop.
        QTRY_VERIFY_WITH_TIMEOUT(hungUp, 5000);
        QCOMPARE(commands.back().left, 0);
        QCOMPARE(commands.back().right, 0);
    }

    void nobodyThereIsAFailure()
    {
        QTcpServer probe;
        QVERIFY(probe.listen(QHostAddress::LocalHost));
        const QString port = QString::number(probe.serverPort());
        probe.close();
        const test::ProcessRun r = test::runProcess(QStringLiteral(TANDEM_CLI),
            {QStringLiteral("drive"), QStringLiteral("--host"), QStringLiteral("127.0.0.1"),
                QStringLiteral("--port"), port, QStringLiteral("--left"), QStringLiteral("50"),
                QStringLiteral("--right"), QStringLiteral("50"), QStringLiteral("--duration"),
                QStringLiteral("0.6")},
            30000);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QStringLiteral("127.0.0.1:") + port), qPrintable(r.err));
    }

    void refusals()
    {
        for (const QStringList& args :
            {QStringList{QStringLiteral("drive"), QStringLiteral("--left"), QStringLiteral("1"),
                 QStringLiteral("--right"), QStringLiteral("1"), QStringLiteral("--duration"),
                 QStringLiteral("1")},
                QStringList{QStringLiteral("drive"), QStringLiteral("--host"),
                    QStringLiteral("127.0.0.1"), QStringLiteral("--left"), QStringLiteral("400"),
                    QStringLiteral("--right"), QStringLiteral("1"), QStringLiteral("--duration"),
                    QStringLiteral("1")}}) {
            const test::ProcessRun r = test::runProcess(QStringLiteral(TANDEM_CLI), args, 30000);
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(
                r.err.contains(args.contains(QStringLiteral("400")) ? QStringLiteral("--left")
                                                                    : QStringLiteral("--host")),
                qPrintable(r.err));
        }
    }
};

QTEST_GUILESS_MAIN(TestCliDrive)
#include "testclidrive.moc"
