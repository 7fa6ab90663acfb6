#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QHostAddress>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "sim/mjpegserver.h"
#include "testsupport.h"

class TestGuiLaunch : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void startsShowsAndSavesAScreenshot_data()
    {
        QTest::addColumn<QString>("lang");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("hr") << QStringLiteral("hr");
        QTest::newRow("fr") << QStringLiteral("fr");
    }
    void startsShowsAndSavesAScreenshot()
    {
        QFETCH(QString, lang);
        QTemporaryDir dir;
        const QString shot = dir.filePath(QStringLiteral("shot.png"));
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(TANDEM_GUI),
            {QStringLiteral("--lang"), lang, QStringLiteral("--screenshot"), shot,
                QStringLiteral("--cascade"),
                tandem::test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml")),
                tandem::test::opencvData(QStringLiteral("messi5.jpg"))});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const QImage image(shot);
        QVERIFY(!image.isNull());
        QVERIFY(image.width() >= 800);
    }

    void opensOnTheSimulatedWorldAndQuitsAfter()
    {
        // The README's run command's program with no arguments, under a real X server: the
        // simulated world live, then the last line.
        const QString xvfb = QStandardPaths::findExecutable(QStringLiteral("xvfb-run"));
        QVERIFY2(!xvfb.isEmpty(), "xvfb-run is missing (package xvfb)");
        QProcess p;
        p.start(xvfb,
            {QStringLiteral("-a"), QStringLiteral(TANDEM_GUI), QStringLiteral("--quit-after"),
                QStringLiteral("5")});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const QStringList lines
            = QString::fromUtf8(p.readAllStandardOutput()).trimmed().split(u'\n');
        static const QRegularExpression last(QStringLiteral(
            "^frames=(\\d+) dropped=(\\d+) detect_ms_p50=([0-9.]+) gui_ms_p95=([0-9.]+)$"));
        const auto m = last.match(lines.last());
        QVERIFY2(m.hasMatch(), qPrintable(lines.last()));
        // About 15 frames a second for five seconds, minus the start: some, not none.
        QVERIFY2(m.captured(1).toInt() >= 10, qPrintable(lines.last()));
        QVERIFY(m.captured(3).toDouble() > 0);
        QVERIFY(m.captured(4).toDouble() > 0);
    }

    void aSourceThatStallsRecordsAndQuitsOnTime()
    {
        // A camera that sends frames for a second, then nothing, the connection held open.
        tandem::MjpegServer camera;
        QVERIFY(camera.listen(QHostAddress::LocalHost, 0));
        std::vector<uchar> jpeg;
        QVERIFY(cv::imencode(".jpg", tandem::test::readImage(QStringLiteral("messi5.jpg")), jpeg));
        const QByteArray frame(reinterpret_cast<const char*>(jpeg.data()), qsizetype(jpeg.size()));
        QTimer publish;
        QObject::connect(&publish, &QTimer::timeout, &camera, [&] { camera.publish(frame); });
        publish.start(66);
        QTimer::singleShot(1000, &publish, &QTimer::stop);

        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("session"));
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        QElapsedTimer clock;
        clock.start();
        p.start(QStringLiteral(TANDEM_GUI),
            {QStringLiteral("--source"),
                QStringLiteral("http://127.0.0.1:%1/?action=stream").arg(camera.port()),
                QStringLiteral("--record"), session, QStringLiteral("--quit-after"),
                QStringLiteral("4")});
        // The camera is served from this event loop: wait without blocking it.
        QTRY_VERIFY_WITH_TIMEOUT(p.state() == QProcess::NotRunning, 60000);
        const qint64 ranMs = clock.elapsed();
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QVERIFY2(QString::fromUtf8(p.readAllStandardOutput()).startsWith(QStringLiteral("frames=")),
            "the --quit-after line");
        // The stream stalled after a second; the window still quits on time (start-up included).
        QVERIFY2(ranMs < 4000 + 2500, qPrintable(QString::number(ranMs)));
        // The recording is finished and replays frame for frame.
        QVERIFY(QFile::exists(QDir(session).filePath(QStringLiteral("telemetry.csv"))));
        const tandem::test::ProcessRun replay = tandem::test::runProcess(QStringLiteral(TANDEM_CLI),
            {QStringLiteral("replay"), session, QStringLiteral("--check")});
        QVERIFY2(replay.exitCode == 0, qPrintable(replay.err));
        QVERIFY2(replay.out.contains(QStringLiteral("matched=")), qPrintable(replay.out));
    }

    void quitAfterRefusesANonNumber()
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(
            QStringLiteral(TANDEM_GUI), {QStringLiteral("--quit-after"), QStringLiteral("soon")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY(p.readAllStandardError().contains("--quit-after: 'soon'"));
    }

    void profileThatCannotBeReadIsNamed()
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(TANDEM_GUI),
            {QStringLiteral("--profile"), QStringLiteral("/nonexistent/camera.json"),
                QStringLiteral("--quit-after"), QStringLiteral("1")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 2);
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("--profile: /nonexistent/camera.json"), err.constData());
    }
};

QTEST_GUILESS_MAIN(TestGuiLaunch)
#include "testguilaunch.moc"
