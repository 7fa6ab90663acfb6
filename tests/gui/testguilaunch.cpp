#include <QImage>
#include <QProcess>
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
};

QTEST_APPLESS_MAIN(TestGuiLaunch)
#include "testguilaunch.moc"
