#include <QProcess>
#include <QRegularExpression>
#include <QTcpServer>
#include <QTcpSocket>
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
