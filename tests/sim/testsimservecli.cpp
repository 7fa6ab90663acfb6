#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>

#include "robot/wifibotprotocol.h"
#include "testsupport.h"

using namespace tandem::wifibot;

class TestSimServeCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void servesThenQuits()
    {
        QProcess p;
        const tandem::test::SimServePorts ports
            = tandem::test::startSimServe(p, QStringLiteral(TANDEM_CLI), 4,
                {QStringLiteral("--trajectory"), QStringLiteral("figure8")});
        QByteArray out = ports.banner;
        QVERIFY2(ports.protocol != 0 && ports.camera != 0, out.constData());

        QTcpSocket robot;
        robot.connectToHost(QHostAddress::LocalHost, ports.protocol);
        QVERIFY(robot.waitForConnected(3000));
        const auto frame = encodeCommand({50, 50});
        robot.write(reinterpret_cast<const char*>(frame.data()), qint64(frame.size()));
        QByteArray reply;
        while (reply.size() < 21 && robot.waitForReadyRead(2000)) {
            reply += robot.readAll();
        }
        QCOMPARE(reply.size(), 21);
        QVERIFY(decodeReply(reinterpret_cast<const std::uint8_t*>(reply.constData())));

        QVERIFY(p.waitForFinished(15000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 0);
        out += p.readAllStandardOutput();
        QVERIFY2(out.contains("served 1 commands"), out.constData());
    }

    void truthHasARowPerRobot()
    {
        // With three robots: a row per robot and tick, robot 0 (the leader) first, the same
        // time on the three; robots 1 and 2 are elsewhere than the leader.
        QTemporaryDir dir;
        const QString truth = dir.filePath(QStringLiteral("truth.csv"));
        QProcess p;
        const tandem::test::SimServePorts ports = tandem::test::startSimServe(p,
            QStringLiteral(TANDEM_CLI), 2,
            {QStringLiteral("--robots"), QStringLiteral("3"), QStringLiteral("--truth"), truth});
        QVERIFY2(ports.protocol != 0, ports.banner.constData());
        QVERIFY(p.waitForFinished(15000));
        QCOMPARE(p.exitCode(), 0);
        QFile f(truth);
        QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList rows = QString::fromUtf8(f.readAll()).trimmed().split(u'\n');
        QCOMPARE(rows[0],
            QStringLiteral("t_s,true_distance_cm,true_offset_cm,leader_x_cm,leader_y_cm,"
                           "follower_x_cm,follower_y_cm,robot"));
        QVERIFY2(rows.size() >= 1 + 3 * 10, qPrintable(QString::number(rows.size())));
        QCOMPARE((rows.size() - 1) % 3, 0);
        for (qsizetype i = 1; i + 2 < rows.size(); i += 3) {
            const QStringList a = rows[i].split(u',');
            const QStringList b = rows[i + 1].split(u',');
            const QStringList c = rows[i + 2].split(u',');
            QCOMPARE(a.size(), 8);
            QCOMPARE(a[7], QStringLiteral("0"));
            QCOMPARE(b[7], QStringLiteral("1"));
            QCOMPARE(c[7], QStringLiteral("2"));
            QCOMPARE(b[0], a[0]);
            QCOMPARE(c[0], a[0]);
            QCOMPARE(b[5], a[5]); // the one follower
            QVERIFY(b[3] != a[3] || b[4] != a[4]);
        }
    }

    void refusesBadSettings_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("mention");
        QTest::newRow("bind") << QStringList{QStringLiteral("--bind"), QStringLiteral("localhost!")}
                              << 2 << QStringLiteral("--bind");
        QTest::newRow("trajectory")
            << QStringList{QStringLiteral("--trajectory"), QStringLiteral("zigzag")} << 2
            << QStringLiteral("zigzag");
        QTest::newRow("port") << QStringList{QStringLiteral("--port"), QStringLiteral("70000")} << 2
                              << QStringLiteral("--port");
    }
    void refusesBadSettings()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, mention);
        QProcess p;
        p.start(QStringLiteral(TANDEM_CLI), QStringList{QStringLiteral("sim-serve")} + args);
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(p.exitCode(), exitCode);
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains(mention));
    }

    void portInUse()
    {
        QTcpServer taken;
        QVERIFY(taken.listen(QHostAddress::LocalHost, 0));
        QProcess p;
        p.start(QStringLiteral(TANDEM_CLI),
            {QStringLiteral("sim-serve"), QStringLiteral("--port"),
                QString::number(taken.serverPort()), QStringLiteral("--camera-port"),
                QStringLiteral("0")});
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(p.exitCode(), 1);
        QVERIFY(QString::fromUtf8(p.readAllStandardError())
                    .contains(QString::number(taken.serverPort())));
    }
};

QTEST_GUILESS_MAIN(TestSimServeCli)
#include "testsimservecli.moc"
