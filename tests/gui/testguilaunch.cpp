#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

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

QTEST_APPLESS_MAIN(TestGuiLaunch)
#include "testguilaunch.moc"
