// tandem-cli dataset: the forms checks outside the tests run (check, stats, convert,
// from-video), their exit codes and their lines, on the committed fixtures and real files.
#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/imglabdataset.h"
#include "testsupport.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, 120000);
}

QString fixture(const char* name)
{
    return test::testData(QStringLiteral("imglab/") + QLatin1String(name));
}

QStringList lines(const QString& text)
{
    return text.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

void writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

} // namespace

class TestCliDataset : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void checkAGoodFile()
    {
        const QString file = fixture("dlib-every-field.xml");
        const auto r = cli({QStringLiteral("dataset"), QStringLiteral("check"), file});
        QVERIFY(!r.crashed);
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(lines(r.out),
            QStringList{file + QStringLiteral(": ok, 3 images, 4 boxes (1 ignored)")});
        QVERIFY(r.err.isEmpty());
    }

    void checkRefusesWithOneLinePerProblem()
    {
        const QString values = fixture("broken-values.xml");
        auto r = cli({QStringLiteral("dataset"), QStringLiteral("check"), values});
        QCOMPARE(r.exitCode, 1);
        const QStringList expected{
            values + QStringLiteral(":5:5: <box> left='x2' is not a whole number"),
            values + QStringLiteral(":6:5: <box> with a negative width or height"),
            values + QStringLiteral(":6:5: <box> angle='1.5rad' is not a number"),
            values + QStringLiteral(":9:7: <box> gender='robot' is not male, female or unknown"),
            values + QStringLiteral(":9:95: <part> name='p' appears twice in one <box>")};
        QCOMPARE(lines(r.err), expected);
        QVERIFY(r.out.isEmpty());

        const QString truncated = fixture("broken-truncated.xml");
        r = cli({QStringLiteral("dataset"), QStringLiteral("check"), truncated});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(lines(r.err),
            QStringList{truncated + QStringLiteral(":8:136: Premature end of document.")});

        const QString noTop = fixture("broken-no-top.xml");
        r = cli({QStringLiteral("dataset"), QStringLiteral("check"), noTop});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(lines(r.err),
            QStringList{noTop + QStringLiteral(":5:5: <box> without the 'top' attribute")});
    }

    void checkImagesNamesEachMissingFile()
    {
        QTemporaryDir dir;
        QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("here.png")).toStdString(),
            cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(0))));
        const QString file = dir.filePath(QStringLiteral("set.xml"));
        writeAll(file,
            "<?xml version='1.0' encoding='ISO-8859-1'?>\n<dataset>\n<images>\n"
            "  <image file='here.png'/>\n  <image file='gone.png'>\n  </image>\n"
            "</images>\n</dataset>");
        auto r = cli({QStringLiteral("dataset"), QStringLiteral("check"), file});
        QCOMPARE(r.exitCode, 0);
        r = cli(
            {QStringLiteral("dataset"), QStringLiteral("check"), file, QStringLiteral("--images")});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(lines(r.err),
            QStringList{file
                + QStringLiteral(":5:3: image file '%1' does not exist")
                      .arg(dir.filePath(QStringLiteral("gone.png")))});
        QFile::copy(
            dir.filePath(QStringLiteral("here.png")), dir.filePath(QStringLiteral("gone.png")));
        r = cli(
            {QStringLiteral("dataset"), QStringLiteral("check"), file, QStringLiteral("--images")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(lines(r.out),
            QStringList{file
                + QStringLiteral(": ok, 2 images, 0 boxes (0 ignored), every image file exists")});
    }

    void usageErrors()
    {
        auto r = cli({QStringLiteral("dataset")});
        QCOMPARE(r.exitCode, 2);
        r = cli({QStringLiteral("dataset"), QStringLiteral("check")});
        QCOMPARE(r.exitCode, 2);
        r = cli({QStringLiteral("dataset"), QStringLiteral("frobnicate")});
        QCOMPARE(r.exitCode, 2);
        r = cli({QStringLiteral("dataset"), QStringLiteral("check"),
            QStringLiteral("/nonexistent/x.xml")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.startsWith(QStringLiteral("/nonexistent/x.xml:1:1: cannot be opened")));
        r = cli({QStringLiteral("dataset"), QStringLiteral("convert"), QStringLiteral("--in"),
            fixture("dlib-every-field.xml"), QStringLiteral("--out"), QStringLiteral("/tmp/x"),
            QStringLiteral("--to"), QStringLiteral("csv")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains(QStringLiteral("--to: 'csv' is not one of: imglab, voc, yolo")));
    }

    void stats()
    {
        const auto r = cli(
            {QStringLiteral("dataset"), QStringLiteral("stats"), fixture("dlib-every-field.xml")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(lines(r.out),
            (QStringList{
                QStringLiteral("images=3 boxes=4 ignored=1 images_without_boxes=2 labels=3"),
                QStringLiteral("label=(none) boxes=2 ignored=0"),
                QStringLiteral("label=only label boxes=1 ignored=0"),
                QStringLiteral("label=wifi_front boxes=1 ignored=1"),
                QStringLiteral("box_width min=0 max=100"),
                QStringLiteral("box_height min=0 max=40"),
                QStringLiteral("box_aspect min=1.000 max=2.500")}));
    }

    void fromVideoThenConvertAround()
    {
        QTemporaryDir dir;
        const QString video = test::opencvData(QStringLiteral("vtest.avi"));
        const QString out = dir.filePath(QStringLiteral("v"));
        auto r = cli({QStringLiteral("dataset"), QStringLiteral("from-video"), video,
            QStringLiteral("--out"), out, QStringLiteral("--every"), QStringLiteral("200")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QString xml = out + QStringLiteral("/dataset.xml");
        QCOMPARE(lines(r.out),
            QStringList{xml
                + QStringLiteral(": 4 frames of %1 (every 200), 768x576, in %2/frames")
                      .arg(video, out)});
        QString error;
        auto d = ImglabDataset::load(xml, &error);
        QVERIFY2(d, qPrintable(error));
        QCOMPARE(d->images.size(), size_t(4)); // frames 0, 200, 400, 600 of 795
        QCOMPARE(d->images[3].file, QStringLiteral("frames/000600.png"));
        QVERIFY(QFile::exists(out + QStringLiteral("/frames/000600.png")));
        r = cli(
            {QStringLiteral("dataset"), QStringLiteral("check"), xml, QStringLiteral("--images")});
        QCOMPARE(r.exitCode, 0);

        // Annotate two frames, then imglab -> VOC -> imglab and imglab -> YOLO -> imglab.
        ImglabBox a;
        a.rect = cv::Rect(100, 50, 50, 22);
        a.label = QStringLiteral("wifi_front");
        ImglabBox b;
        b.rect = cv::Rect(700, 500, 68, 76);
        b.label = QStringLiteral("wifi_side");
        ImglabBox ignored;
        ignored.rect = cv::Rect(0, 0, 10, 10);
        ignored.ignore = true;
        d->images[1].boxes = {a, ignored};
        d->images[2].boxes = {b};
        QVERIFY(d->save(xml, &error));

        const QString voc = dir.filePath(QStringLiteral("voc"));
        r = cli({QStringLiteral("dataset"), QStringLiteral("convert"), QStringLiteral("--in"), xml,
            QStringLiteral("--out"), voc, QStringLiteral("--to"), QStringLiteral("voc")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(lines(r.out),
            QStringList{QStringLiteral("converted %1 (imglab) to %2 (voc): 4 images, 3 boxes")
                            .arg(xml, voc)});
        const QString fromVoc = dir.filePath(QStringLiteral("from-voc.xml"));
        r = cli({QStringLiteral("dataset"), QStringLiteral("convert"), QStringLiteral("--in"), voc,
            QStringLiteral("--out"), fromVoc});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(lines(r.out),
            QStringList{QStringLiteral("converted %1 (voc) to %2 (imglab): 4 images, 3 boxes")
                            .arg(voc, fromVoc)});
        auto back = ImglabDataset::load(fromVoc, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->images[1].file, QStringLiteral("v/frames/000200.png"));
        QVERIFY(back->images[1].boxes == d->images[1].boxes);
        QVERIFY(back->images[2].boxes == d->images[2].boxes);

        const QString yolo = dir.filePath(QStringLiteral("yolo"));
        r = cli({QStringLiteral("dataset"), QStringLiteral("convert"), QStringLiteral("--in"), xml,
            QStringLiteral("--out"), yolo, QStringLiteral("--to"), QStringLiteral("yolo")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(lines(r.out),
            QStringList{QStringLiteral("converted %1 (imglab) to %2 (yolo): 4 images, 2 boxes, 1 "
                                       "ignored boxes left out, classes wifi_front,wifi_side")
                            .arg(xml, yolo)});
        const QString fromYolo = dir.filePath(QStringLiteral("from-yolo.xml"));
        r = cli({QStringLiteral("dataset"), QStringLiteral("convert"), QStringLiteral("--in"), yolo,
            QStringLiteral("--out"), fromYolo});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        back = ImglabDataset::load(fromYolo, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->images[1].boxes.size(), size_t(1));
        QVERIFY(back->images[1].boxes[0] == a);
        QVERIFY(back->images[2].boxes[0] == b);

        // A YOLO folder named as the output without --to is read for its form.
        r = cli({QStringLiteral("dataset"), QStringLiteral("convert"), QStringLiteral("--in"), xml,
            QStringLiteral("--out"), dir.filePath(QStringLiteral("nothing"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains(QStringLiteral("say --to imglab|voc|yolo")));
        r = cli({QStringLiteral("dataset"), QStringLiteral("convert"), QStringLiteral("--in"), xml,
            QStringLiteral("--out"), yolo});
        QCOMPARE(r.exitCode, 0);
    }

    void fromVideoRefusesAMissingVideo()
    {
        QTemporaryDir dir;
        const auto r = cli({QStringLiteral("dataset"), QStringLiteral("from-video"),
            dir.filePath(QStringLiteral("none.avi")), QStringLiteral("--out"), dir.path()});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains(QStringLiteral("none.avi: no such video file")));
        const auto bad = cli({QStringLiteral("dataset"), QStringLiteral("from-video"),
            test::opencvData(QStringLiteral("vtest.avi")), QStringLiteral("--out"), dir.path(),
            QStringLiteral("--every"), QStringLiteral("0")});
        QCOMPARE(bad.exitCode, 2);
    }

    void fromImages()
    {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("imgs")));
        for (const char* name : {"b.png", "a.png"}) {
            QVERIFY(cv::imwrite(
                dir.filePath(QStringLiteral("imgs/") + QLatin1String(name)).toStdString(),
                cv::Mat(6, 8, CV_8UC3, cv::Scalar::all(0))));
        }
        const QString file = dir.filePath(QStringLiteral("set.xml"));
        const auto r = cli({QStringLiteral("dataset"), QStringLiteral("from-images"),
            dir.filePath(QStringLiteral("imgs")), QStringLiteral("--out"), file});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(lines(r.out),
            QStringList{
                file + QStringLiteral(": 2 images of ") + dir.filePath(QStringLiteral("imgs"))});
        QString error;
        const auto d = ImglabDataset::load(file, &error);
        QVERIFY(d);
        QCOMPARE(d->images[0].file, QStringLiteral("imgs/a.png"));
        QCOMPARE(d->images[0].width, 8);
        QCOMPARE(d->images[0].height, 6);
    }
};

QTEST_APPLESS_MAIN(TestCliDataset)
#include "testclidataset.moc"
