#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "detection/cascadebank.h"
#include "testsupport.h"

using namespace tandem;

class TestCascadeBank : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void loadsEveryFormat()
    {
        CascadeBank bank;
        const QString tilted = test::stockCascade(QStringLiteral("haarcascade_fullbody.xml"));
        const QString old
            = test::stockCascade(QStringLiteral("haarcascade_licence_plate_rus_16stages.xml"));
        const QString lbp = QDir(QStringLiteral(TANDEM_STOCK_LBP_DIR))
                                .filePath(QStringLiteral("lbpcascade_frontalface.xml"));
        QCOMPARE(bank.load(QStringList{tilted, old, lbp}), 3);
        QCOMPARE(bank.size(), 3);
        QVERIFY(bank.errors().empty());

        QCOMPARE(bank.info(0).name, QStringLiteral("haarcascade_fullbody"));
        QCOMPARE(bank.info(0).windowSize, cv::Size(14, 28));
        QCOMPARE(bank.info(0).featureType, QStringLiteral("HAAR"));
        // The old haartraining format (type_id opencv-haar-classifier), converted by OpenCV.
        QCOMPARE(bank.info(1).name, QStringLiteral("haarcascade_licence_plate_rus_16stages"));
        QCOMPARE(bank.info(1).windowSize, cv::Size(64, 16));
        QCOMPARE(bank.info(2).featureType, QStringLiteral("LBP"));
        QCOMPARE(bank.indexOf(QStringLiteral("lbpcascade_frontalface")), 2);
        QCOMPARE(bank.indexOf(QStringLiteral("nope")), -1);
    }

    void loadedCascadesDetect()
    {
        // The bank's classifiers are the real ones: they find Messi's face, tilted Haar included.
        CascadeBank bank;
        bank.load(test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml")));
        bank.load(QDir(QStringLiteral(TANDEM_STOCK_LBP_DIR))
                      .filePath(QStringLiteral("lbpcascade_frontalface.xml")));
        cv::Mat grey;
        cv::cvtColor(test::readImage(QStringLiteral("messi5.jpg")), grey, cv::COLOR_BGR2GRAY);
        for (int i = 0; i < bank.size(); ++i) {
            std::vector<cv::Rect> faces;
            bank.classifier(i).detectMultiScale(grey, faces, 1.1, 3);
            bool found = false;
            for (const cv::Rect& f : faces) {
                found = found || (f & cv::Rect(247, 66, 75, 75)).area() > 0.5 * 75 * 75;
            }
            QVERIFY2(found, qPrintable(bank.info(i).name));
        }
    }

    void badFilesAreNamedAndTheOthersKeepWorking_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("problem");
        QTest::newRow("missing") << QStringLiteral("/nonexistent/wifi_side.xml")
                                 << QStringLiteral("no such file");
        QTest::newRow("malformed") << test::testData(QStringLiteral("malformed_cascade.xml"))
                                   << QStringLiteral("malformed cascade XML");
        QTest::newRow("not a cascade") << test::testData(QStringLiteral("not_a_cascade.xml"))
                                       << QStringLiteral("not an OpenCV cascade");
        QTest::newRow("not XML") << test::testData(QStringLiteral("not_an_image.png"))
                                 << QStringLiteral("malformed cascade XML");
        QTest::newRow("folder") << QStringLiteral(TANDEM_TEST_DATA_DIR)
                                << QStringLiteral("is a folder");
    }
    void badFilesAreNamedAndTheOthersKeepWorking()
    {
        QFETCH(QString, path);
        QFETCH(QString, problem);
        CascadeBank bank;
        const QString good = test::stockCascade(QStringLiteral("haarcascade_eye.xml"));
        QCOMPARE(bank.load(QStringList{good, path, good}), 2);
        QCOMPARE(bank.size(), 2);
        QCOMPARE(int(bank.errors().size()), 1);
        const QString message = bank.errors().front().message;
        QVERIFY2(message.contains(path), qPrintable(message));
        QVERIFY2(message.contains(problem), qPrintable(message));
        QVERIFY(!bank.classifier(1).empty());
    }

    void malformedXmlNamesTheLine()
    {
        CascadeBank bank;
        QVERIFY(!bank.load(test::testData(QStringLiteral("malformed_cascade.xml"))));
        QVERIFY2(
            bank.errorString().contains(QStringLiteral("line ")), qPrintable(bank.errorString()));
    }

    void directoryLoadsXmlSortedByName()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QFile::copy(test::stockCascade(QStringLiteral("haarcascade_eye.xml")),
            dir.filePath(QStringLiteral("wifi_side.xml")));
        QFile::copy(test::stockCascade(QStringLiteral("haarcascade_eye.xml")),
            dir.filePath(QStringLiteral("wifi_all.xml")));
        QFile notes(dir.filePath(QStringLiteral("notes.txt")));
        QVERIFY(notes.open(QIODevice::WriteOnly));
        notes.write("not a cascade");
        notes.close();
        CascadeBank bank;
        QCOMPARE(bank.loadDirectory(dir.path()), 2);
        QCOMPARE(
            bank.names(), (QStringList{QStringLiteral("wifi_all"), QStringLiteral("wifi_side")}));
        QCOMPARE(bank.info(0).role, CascadeRole::All);
        QCOMPARE(bank.info(1).role, CascadeRole::Side);
    }

    void emptyDirectoryIsAnError()
    {
        QTemporaryDir dir;
        CascadeBank bank;
        QCOMPARE(bank.loadDirectory(dir.path()), 0);
        QVERIFY(bank.errorString().contains(QStringLiteral("no *.xml")));
        CascadeBank missing;
        QCOMPARE(missing.loadDirectory(QStringLiteral("/nonexistent/cascades")), 0);
        QVERIFY(missing.errorString().contains(QStringLiteral("/nonexistent/cascades")));
    }
};

QTEST_APPLESS_MAIN(TestCascadeBank)
#include "testcascadebank.moc"
