#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTest>

#include "install/datapaths.h"

using namespace tandem;

namespace {

QByteArray contents(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestDataPaths : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void beforeTheApplicationObjectTheStagedFiles()
    {
        // No QCoreApplication yet (QTEST_APPLESS_MAIN): the kernel's idea of the executable.
        // This test runs from build/release/tests/, beside build/release/share/tandem/ that the
        // build stages: the very files of the checkout.
        QVERIFY(QCoreApplication::instance() == nullptr);
        const QString shipped = dataPath(QStringLiteral("cascades"));
        QVERIFY2(QFileInfo(shipped).isAbsolute(), qPrintable(shipped));
        QVERIFY2(!shipped.startsWith(QStringLiteral(TANDEM_SOURCE_DIR "/cascades")),
            qPrintable(shipped));
        for (const char* name : {"wifi_all.xml", "wifi_front_back.xml", "wifi_side.xml",
                 "wifi_fb_extreme.xml", "wifi_side_extreme.xml", "sim-distance-profile.json"}) {
            const QString file = QDir(shipped).filePath(QString::fromLatin1(name));
            const QByteArray staged = contents(file);
            QVERIFY2(!staged.isEmpty(), qPrintable(file));
            QCOMPARE(staged,
                contents(
                    QStringLiteral(TANDEM_SOURCE_DIR "/cascades/") + QString::fromLatin1(name)));
        }
        QCOMPARE(contents(dataPath(QStringLiteral("sim-leader.png"))),
            contents(QStringLiteral(TANDEM_SOURCE_DIR "/docs/sim-leader.png")));
    }

    void withTheApplicationObjectTheSameFolder()
    {
        const QString before = dataPath();
        int argc = 1;
        char name[] = "test_datapaths";
        char* argv[] = {name, nullptr};
        const QCoreApplication app(argc, argv);
        QCOMPARE(dataPath(), before);
        QCOMPARE(QDir(dataPath()).dirName(), QStringLiteral("tandem"));
        QCOMPARE(dataPath(QStringLiteral("cascades/../sim-leader.png")),
            dataPath(QStringLiteral("sim-leader.png")));
    }
};

QTEST_APPLESS_MAIN(TestDataPaths)
#include "testdatapaths.moc"
