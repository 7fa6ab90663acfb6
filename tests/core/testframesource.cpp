#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "testsupport.h"
#include "video/framesource.h"

using namespace tandem;

class TestFrameSource : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void singleImage()
    {
        QString error;
        auto source = openFrameSource(test::opencvData(QStringLiteral("messi5.jpg")), &error);
        QVERIFY2(source, qPrintable(error));
        Frame frame;
        QVERIFY(source->read(frame));
        QCOMPARE(frame.image.cols, 548);
        QCOMPARE(frame.image.rows, 342);
        QCOMPARE(frame.name, QStringLiteral("messi5.jpg"));
        QVERIFY(!source->read(frame));
        QVERIFY(source->errorString().isEmpty());
    }

    void folderSortedByName()
    {
        QTemporaryDir dir;
        QFile::copy(
            test::opencvData(QStringLiteral("messi5.jpg")), dir.filePath(QStringLiteral("b.jpg")));
        QFile::copy(
            test::opencvData(QStringLiteral("left01.jpg")), dir.filePath(QStringLiteral("a.jpg")));
        QFile::copy(test::testData(QStringLiteral("not_a_cascade.xml")),
            dir.filePath(QStringLiteral("c.xml")));
        QString error;
        auto source = openFrameSource(dir.path(), &error);
        QVERIFY2(source, qPrintable(error));
        Frame frame;
        QVERIFY(source->read(frame));
        QCOMPARE(frame.name, QStringLiteral("a.jpg"));
        QCOMPARE(frame.index, 0);
        QVERIFY(source->read(frame));
        QCOMPARE(frame.name, QStringLiteral("b.jpg"));
        QCOMPARE(frame.index, 1);
        QVERIFY(!source->read(frame));
    }

    void video()
    {
        QString error;
        auto source = openFrameSource(test::opencvData(QStringLiteral("vtest.avi")), &error);
        QVERIFY2(source, qPrintable(error));
        Frame frame;
        for (int i = 0; i < 3; ++i) {
            QVERIFY(source->read(frame));
            QCOMPARE(frame.index, i);
            QCOMPARE(frame.image.cols, 768);
        }
    }

    void badInputsAreNamed_data()
    {
        QTest::addColumn<QString>("input");
        QTest::addColumn<QString>("problem");
        QTest::newRow("missing") << QStringLiteral("/nonexistent/frame.png")
                                 << QStringLiteral("no such file");
        QTest::newRow("bad video") << test::testData(QStringLiteral("not_a_video.avi"))
                                   << QStringLiteral("cannot be opened");
        QTest::newRow("closed port") << QStringLiteral("http://127.0.0.1:9/?action=stream")
                                     << QStringLiteral("cannot be opened");
        QTest::newRow("no camera") << QStringLiteral("camera:63")
                                   << QStringLiteral("camera:63 (/dev/video63): cannot be opened");
        QTest::newRow("bad url") << QStringLiteral("http://") << QStringLiteral("not a valid URL");
    }
    void badInputsAreNamed()
    {
        QFETCH(QString, input);
        QFETCH(QString, problem);
        QString error;
        auto source = openFrameSource(input, &error);
        QVERIFY(!source);
        QVERIFY2(error.contains(input), qPrintable(error));
        QVERIFY2(error.contains(problem), qPrintable(error));
    }

    void undecodableImageIsNamed()
    {
        QString error;
        const QString path = test::testData(QStringLiteral("not_an_image.png"));
        auto source = openFrameSource(path, &error);
        QVERIFY(source);
        Frame frame;
        QVERIFY(!source->read(frame));
        QVERIFY(source->errorString().contains(path));
        QVERIFY(source->errorString().contains(QStringLiteral("not a decodable image")));
    }

    void emptyFolder()
    {
        QTemporaryDir dir;
        QString error;
        QVERIFY(!openFrameSource(dir.path(), &error));
        QVERIFY2(error.contains(QStringLiteral("holds no image")), qPrintable(error));
    }
};

QTEST_APPLESS_MAIN(TestFrameSource)
#include "testframesource.moc"
