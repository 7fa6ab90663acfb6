#include <QElapsedTimer>
#include <QProcess>
#include <QRegularExpression>
#include <QTcpServer>
#include <QTest>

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
        server.start(QStringLiteral(TANDEM_CLI),
            {QStringLiteral("sim-serve"), QStringLiteral("--port"), QStringLiteral("0"),
                QStringLiteral("--camera-port"), QStringLiteral("0"),
                QStringLiteral("--quit-after"), QStringLiteral("8")});
        QVERIFY(server.waitForStarted());
        const test::SimServePorts ports = test::waitForSimServe(server);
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
        QVERIFY(s.captured(1).toInt() >= 35); // one reply per 50 ms frame
        server.kill();
        server.waitForFinished();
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
