#include <QFile>
#include <QFileInfo>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "detection/detector.h"
#include "detectionview.h"
#include "imagetablepanel.h"
#include "mainwindow.h"
#include "testsupport.h"

using namespace tandem;

namespace {

/** The CSV's lines, each split at its commas (the test's files hold no quoted comma). */
QList<QStringList> readCsv(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        return {};
    }
    QList<QStringList> rows;
    for (const QByteArray& line : file.readAll().split('\n')) {
        if (!line.isEmpty()) {
            rows << QString::fromUtf8(line).split(QLatin1Char(','));
        }
    }
    return rows;
}

} // namespace

class TestImageTable : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void tableOfStillImagesExportsAsCsv()
    {
        const QString face = test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"));
        const QString eye = test::stockCascade(QStringLiteral("haarcascade_eye.xml"));
        const QStringList images{test::opencvData(QStringLiteral("messi5.jpg")),
            test::opencvData(QStringLiteral("baboon.jpg")),
            test::opencvData(QStringLiteral("fruits.jpg")),
            QStringLiteral("/nonexistent/missing.jpg")};
        MainWindow window;
        window.resize(1200, 800);
        window.show();
        window.setCascades({face, eye});
        ImageTablePanel* panel = window.imageTable();
        QVERIFY(panel);
        QSignalSpy finished(panel, &ImageTablePanel::finished);
        QVERIFY(window.openImages(images));
        QVERIFY(panel->isBusy());
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.first().first().toBool(), true);
        QVERIFY(!panel->isBusy());

        // What the detector makes of each image on its own, as the still view runs it.
        SearchOptions search;
        search.tracking = false;
        CascadeBank bank;
        QCOMPARE(bank.load(QStringList{face, eye}), 2);
        Detector detector(std::move(bank), search, window.decisionOptions());
        std::vector<FrameDetection> expected;
        for (int i = 0; i < 3; ++i) {
            detector.reset();
            expected.push_back(detector.detect(test::readImage(QFileInfo(images[i]).fileName())));
        }

        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("table.csv"));
        QString error;
        QVERIFY2(panel->exportCsv(path, &error), qPrintable(error));
        const QList<QStringList> csv = readCsv(path);
        QCOMPARE(csv.size(), 5);
        QCOMPARE(csv[0],
            QStringList({QStringLiteral("image"), QStringLiteral("file"),
                QStringLiteral("haarcascade_frontalface_alt2"), QStringLiteral("haarcascade_eye"),
                QStringLiteral("selected"), QStringLiteral("hit"), QStringLiteral("view_class"),
                QStringLiteral("error")}));
        for (int i = 0; i < 3; ++i) {
            const QStringList& row = csv[i + 1];
            const FrameDetection& d = expected[size_t(i)];
            QCOMPARE(row.size(), 8);
            QCOMPARE(row[0], QString::number(i + 1));
            QCOMPARE(row[1], images[i]);
            QCOMPARE(row[2], QString::number(d.cascades[0].neighbours));
            QCOMPARE(row[3], QString::number(d.cascades[1].neighbours));
            QCOMPARE(row[5], d.decision.hit ? QStringLiteral("1") : QStringLiteral("0"));
            QCOMPARE(row[7], QString());
        }
        for (int i = 0; i < 3; ++i) {
            const int selected = expected[size_t(i)].decision.selected;
            QCOMPARE(csv[i + 1][4],
                selected >= 0 ? QFileInfo(selected == 0 ? face : eye).baseName() : QString());
        }
        // The footballers' faces: the face cascade decides, a hit.
        QCOMPARE(csv[1][4], QStringLiteral("haarcascade_frontalface_alt2"));
        QCOMPARE(csv[1][5], QStringLiteral("1"));
        QVERIFY(csv[1][2].toInt() > window.decisionOptions().minNeighbours);
        // The missing file: no counts, its reason.
        QCOMPARE(csv[4][1], images[3]);
        QCOMPARE(csv[4][2], QString());
        QCOMPARE(csv[4][5], QString());
        QVERIFY2(csv[4][7].contains(QStringLiteral("no such file")), qPrintable(csv[4][7]));

        // On screen: one row per image, the counts and the decision.
        QTableWidget* table = panel->tableWidget();
        QCOMPARE(table->rowCount(), 4);
        QCOMPARE(table->columnCount(), 6);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("messi5.jpg"));
        QCOMPARE(table->item(0, 1)->text(), csv[1][2]);
        QCOMPARE(table->item(1, 2)->text(), csv[2][3]);
        QCOMPARE(table->item(0, 3)->text(), QStringLiteral("haarcascade_frontalface_alt2"));
        QVERIFY(table->item(0, 1)->font().bold());
        QVERIFY(!table->item(0, 2)->font().bold());

        // Clicking an image shows it in the main view.
        QSignalSpy shown(&window, &MainWindow::detectionShown);
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
            table->visualItemRect(table->item(1, 0)).center());
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1 && !window.isBusy(), 60000);
        QCOMPARE(window.view()->image().size(), QSize(512, 512)); // the baboon
        QVERIFY(window.windowTitle().contains(QStringLiteral("baboon.jpg")));
        QCOMPARE(
            window.lastDetection()->cascades[0].neighbours, expected[1].cascades[0].neighbours);
    }

    void exportIsWholeOrNothing()
    {
        MainWindow window;
        window.setCascades(
            {test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml"))});
        QTemporaryDir dir;
        // A file name with a comma is quoted.
        const QString odd = dir.filePath(QStringLiteral("a,b.jpg"));
        QVERIFY(QFile::copy(test::opencvData(QStringLiteral("messi5.jpg")), odd));
        QSignalSpy finished(window.imageTable(), &ImageTablePanel::finished);
        QVERIFY(window.openImages({odd}));
        QVERIFY(finished.wait(120000));
        const QString path = dir.filePath(QStringLiteral("t.csv"));
        QString error;
        QVERIFY(window.imageTable()->exportCsv(path, &error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = file.readAll().split('\n');
        QVERIFY2(
            lines.value(1).startsWith("1,\"" + odd.toUtf8() + "\","), lines.value(1).constData());

        // Into a folder that is not there: refused, nothing written.
        const QString bad = dir.filePath(QStringLiteral("no/such/dir/t.csv"));
        QVERIFY(!window.imageTable()->exportCsv(bad, &error));
        QVERIFY(error.contains(bad));
        QVERIFY(!QFile::exists(bad));

        // Without cascades there is nothing to run.
        MainWindow empty;
        QVERIFY(!empty.openImages({odd}));
    }
};

QTEST_MAIN(TestImageTable)
#include "testimagetable.moc"
