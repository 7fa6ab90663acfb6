// The imglab dataset model, its journal, and the dataset conversions: round trips of fixtures
// written the way dlib 19.24 writes them (tests/data/imglab/dlib-every-field.xml was written by
// dlib's own save_image_dataset_metadata), refused files with their line and column, journal
// recovery after a crash, VOC/YOLO with hand-checked coordinates, datasets from images/videos.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/datasetconvert.h"
#include "annotation/datasetdocument.h"
#include "annotation/datasetimport.h"
#include "annotation/datasetjournal.h"
#include "annotation/imglabdataset.h"
#include "testsupport.h"

using namespace tandem;

namespace {

QString fixture(const char* name)
{
    return test::testData(QStringLiteral("imglab/") + QLatin1String(name));
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(f.write(bytes), bytes.size());
}

ImglabBox box(int x, int y, int w, int h, const char* label = "")
{
    ImglabBox b;
    b.rect = cv::Rect(x, y, w, h);
    b.label = QString::fromUtf8(label);
    return b;
}

} // namespace

class TestImglabDataset : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void dlibFileReadsEveryField()
    {
        QString error;
        const auto d = ImglabDataset::load(fixture("dlib-every-field.xml"), &error);
        QVERIFY2(d, qPrintable(error));
        QCOMPARE(d->name, QStringLiteral("Every field"));
        QCOMPARE(d->comment, QStringLiteral("written by dlib 19.24"));
        QCOMPARE(d->images.size(), size_t(3));
        const ImglabImage& a = d->images[0];
        QCOMPARE(a.file, QStringLiteral("images/frame_0001.png"));
        QCOMPARE(a.width, 640);
        QCOMPARE(a.height, 480);
        QCOMPARE(a.boxes.size(), size_t(4));
        // dlib::rectangle(10, 20, 59, 41): left 10, top 20, right 59, bottom 41 inclusive.
        const ImglabBox& b = a.boxes[0];
        QCOMPARE(b.rect, cv::Rect(10, 20, 50, 22));
        QCOMPARE(b.label, QStringLiteral("wifi_front"));
        QVERIFY(b.difficult && b.truncated && b.occluded && b.ignore);
        QCOMPARE(b.pose, 12.5);
        QCOMPARE(b.detectionScore, 0.123457); // dlib wrote 0.123456789 with 6 digits
        QCOMPARE(b.angle, -0.785398);
        QCOMPARE(b.age, 31.0);
        QCOMPARE(b.gender, ImglabBox::Gender::Female);
        QCOMPARE(b.parts.size(), size_t(2));
        QCOMPARE(b.parts[0].name, QStringLiteral("alpha"));
        QCOMPARE(b.parts[0].position, cv::Point(-3, 7));
        QCOMPARE(b.parts[1].name, QStringLiteral("zeta"));
        QCOMPARE(b.parts[1].position, cv::Point(30, 25));
        QCOMPARE(a.boxes[1].gender, ImglabBox::Gender::Male);
        QCOMPARE(a.boxes[1].angle, 1.23457e+08);
        QCOMPARE(a.boxes[1].detectionScore, 1e-07);
        QCOMPARE(a.boxes[2].rect, cv::Rect(0, 0, 0, 0));
        QCOMPARE(a.boxes[3].label, QStringLiteral("only label"));
        // UTF-8 bytes under dlib's ISO-8859-1 declaration are read as UTF-8.
        QCOMPARE(d->images[1].file, QStringLiteral("caf\u00e9/\u00e9t\u00e9 1.jpg"));
        QVERIFY(!d->latin1Bytes);
        QCOMPARE(d->images[2].file, QStringLiteral("/abs/path/x.png"));
    }

    void dlibFileSavesBackByteForByte_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("dlib, every field") << fixture("dlib-every-field.xml");
        QTest::newRow("unknown elements and attributes") << fixture("unknown-extras.xml");
        QTest::newRow("ISO-8859-1 bytes") << fixture("latin1-bytes.xml");
    }
    void dlibFileSavesBackByteForByte()
    {
        QFETCH(QString, file);
        QString error;
        const auto d = ImglabDataset::load(file, &error);
        QVERIFY2(d, qPrintable(error));
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("out.xml"));
        QVERIFY2(d->save(out, &error), qPrintable(error));
        QByteArray expected = readAll(file);
        if (expected.endsWith('\n')) {
            expected.chop(1); // dlib ends with "</dataset>", no newline; the hand-made fixtures do
        }
        QCOMPARE(readAll(out), expected);
        const auto again = ImglabDataset::load(out, &error);
        QVERIFY2(again, qPrintable(error));
        QVERIFY(*again == *d);
    }

    void unknownThingsSurvive()
    {
        QString error;
        const auto d = ImglabDataset::load(fixture("unknown-extras.xml"), &error);
        QVERIFY2(d, qPrintable(error));
        QCOMPARE(d->extras.size(), size_t(2));
        QCOMPARE(d->extras[0].name, QStringLiteral("version"));
        QCOMPARE(d->extras[0].value, QStringLiteral("2"));
        QCOMPARE(d->extras[1].xml,
            QStringLiteral("<source url='http://x'><camera>wifibot &amp; co</camera></source>"));
        QCOMPARE(d->imagesExtras.size(), size_t(1));
        const ImglabImage& image = d->images[0];
        QCOMPARE(image.extras.size(), size_t(2));
        QCOMPARE(image.extras[0].name, QStringLiteral("camera"));
        QCOMPARE(image.extras[1].xml, QStringLiteral("<meta><k>v</k></meta>"));
        const ImglabBox& b = image.boxes[0];
        QCOMPARE(b.extras.size(), size_t(2));
        QCOMPARE(b.extras[0].value, QStringLiteral("red"));
        QCOMPARE(b.extras[1].xml, QStringLiteral("<note lang='fr'>\u00e0 revoir</note>"));
        QCOMPARE(b.parts[0].extras.size(), size_t(1));
        QCOMPARE(b.parts[0].extras[0].name, QStringLiteral("visible"));
    }

    void latin1BytesSurvive()
    {
        QString error;
        const auto d = ImglabDataset::load(fixture("latin1-bytes.xml"), &error);
        QVERIFY2(d, qPrintable(error));
        QVERIFY(d->latin1Bytes);
        QCOMPARE(d->name, QStringLiteral("Caf\u00e9 Latin-1"));
        QCOMPARE(d->images[0].file, QStringLiteral("fr\u00e9quence/\u00e9t\u00e9.png"));
        QCOMPARE(d->images[0].boxes[0].label, QStringLiteral("d\u00e9j\u00e0"));
        // A character ISO-8859-1 lacks becomes a reference, which reads back as itself.
        ImglabDataset more = *d;
        more.images[0].boxes[0].label = QStringLiteral("\u20ac");
        QStringList errors;
        const auto back = ImglabDataset::fromXml(more.toXml(), QStringLiteral("x"), &errors);
        QVERIFY2(back, qPrintable(errors.join(QLatin1Char('\n'))));
        QCOMPARE(back->images[0].boxes[0].label, QStringLiteral("\u20ac"));
    }

    void savedValuesRoundTrip()
    {
        ImglabDataset d;
        d.name = QStringLiteral("a & b <c>");
        d.comment = QStringLiteral("\u00e9t\u00e9 \u4e2d\u6587");
        ImglabImage image;
        image.file = QStringLiteral("it's & <odd>.png");
        image.width = 320;
        image.height = 240;
        ImglabBox b = box(-5, 7, 50, 22, "wifi_side & co");
        b.angle = 0.1 + 0.2; // needs 17 digits
        b.detectionScore = 2.5;
        b.parts = {{QStringLiteral("z"), {1, 2}, {}}, {QStringLiteral("a"), {3, 4}, {}}};
        image.boxes = {b, box(0, 0, 1, 1)};
        d.images = {image, ImglabImage{QStringLiteral("b.png"), {}}};
        QStringList errors;
        const QByteArray xml = d.toXml();
        QVERIFY(xml.contains("file='it&apos;s &amp; &lt;odd&gt;.png' width='320' height='240'"));
        QVERIFY(xml.contains("angle='0.30000000000000004'"));
        QVERIFY(xml.contains("detection_score='2.5'"));
        // parts as dlib's map orders them
        QVERIFY(xml.indexOf("<part name='a'") < xml.indexOf("<part name='z'"));
        const auto back = ImglabDataset::fromXml(xml, QStringLiteral("mem"), &errors);
        QVERIFY2(back, qPrintable(errors.join(QLatin1Char('\n'))));
        QCOMPARE(back->name, d.name);
        QCOMPARE(back->comment, d.comment);
        QCOMPARE(back->images[0].file, image.file);
        QCOMPARE(back->images[0].boxes[0].angle, b.angle);
        QCOMPARE(back->images[0].boxes[0].label, b.label);
        QCOMPARE(back->images[0].boxes[0].parts[0].name, QStringLiteral("a"));
        QCOMPARE(back->images[1].boxes.size(), size_t(0));
        QCOMPARE(back->toXml(), xml);
    }

    void brokenFilesNameLineAndColumn_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QStringList>("expected");
        QTest::newRow("truncated")
            << fixture("broken-truncated.xml")
            << QStringList{QStringLiteral(":8:136: Premature end of document.")};
        QTest::newRow("no top") << fixture("broken-no-top.xml")
                                << QStringList{
                                       QStringLiteral(":5:5: <box> without the 'top' attribute")};
        QTest::newRow("values")
            << fixture("broken-values.xml")
            << QStringList{QStringLiteral(":5:5: <box> left='x2' is not a whole number"),
                   QStringLiteral(":6:5: <box> with a negative width or height"),
                   QStringLiteral(":6:5: <box> angle='1.5rad' is not a number"),
                   QStringLiteral(":9:7: <box> gender='robot' is not male, female or unknown"),
                   QStringLiteral(":9:95: <part> name='p' appears twice in one <box>")};
    }
    void brokenFilesNameLineAndColumn()
    {
        QFETCH(QString, file);
        QFETCH(QStringList, expected);
        QStringList errors;
        QVERIFY(!ImglabDataset::check(file, &errors));
        QCOMPARE(errors.size(), expected.size());
        for (int i = 0; i < errors.size(); ++i) {
            QCOMPARE(errors[i], file + expected[i]);
        }
        QString error;
        QVERIFY(!ImglabDataset::load(file, &error));
        QCOMPARE(error, file + expected[0]);
    }

    void moreRefusals_data()
    {
        QTest::addColumn<QByteArray>("xml");
        QTest::addColumn<QString>("expected");
        QTest::newRow("root") << QByteArray("<images/>")
                              << QStringLiteral(
                                     "m:1:1: the root element must be <dataset>, not <images>");
        QTest::newRow("empty") << QByteArray("")
                               << QStringLiteral("m:1:1: Premature end of document.");
        QTest::newRow("no file") << QByteArray("<dataset><images>\n <image/></images></dataset>")
                                 << QStringLiteral("m:2:2: <image> without the 'file' attribute");
        QTest::newRow("big") << QByteArray(
            "<dataset><images><image file='a'><box top='1' left='1' width='99999999999' "
            "height='1'/></image></images></dataset>")
                             << QStringLiteral("m:1:34: <box> width='99999999999' is out of range");
        QTest::newRow("part x") << QByteArray(
            "<dataset><images><image file='a'><box top='1' left='1' width='1' height='1'><part "
            "name='n' y='1'/></box></image></images></dataset>")
                                << QStringLiteral("m:1:77: <part> without the 'x' attribute");
        QTest::newRow("bad bool") << QByteArray(
            "<dataset><images><image file='a'><box top='1' left='1' width='1' height='1' "
            "ignore='yes'/></image></images></dataset>")
                                  << QStringLiteral(
                                         "m:1:34: <box> ignore='yes' is not 0, 1, true or false");
        QTest::newRow("raw &")
            << QByteArray("<dataset><images><image file='R&D.png'/></images></dataset>")
            << QStringLiteral("m:1:39: Expected ';', but got '\''."); // dlib's own file with R&D
    }
    void moreRefusals()
    {
        QFETCH(QByteArray, xml);
        QFETCH(QString, expected);
        QStringList errors;
        QVERIFY(!ImglabDataset::fromXml(xml, QStringLiteral("m"), &errors));
        QVERIFY(!errors.isEmpty());
        QCOMPARE(errors[0], expected);
    }

    void dlibNumberForms()
    {
        // What dlib's string_cast reads: hexadecimal after 0x, a leading '+', true/false.
        QStringList errors;
        const auto d = ImglabDataset::fromXml(
            "<dataset><images><image file='a'><box top='0x10' left='+3' width=' 4' height='5' "
            "ignore='TRUE' difficult='false' pose='1e2'/></image></images></dataset>",
            QStringLiteral("m"), &errors);
        QVERIFY2(d, qPrintable(errors.join(QLatin1Char('\n'))));
        const ImglabBox& b = d->images[0].boxes[0];
        QCOMPARE(b.rect, cv::Rect(3, 16, 4, 5));
        QVERIFY(b.ignore);
        QVERIFY(!b.difficult);
        QCOMPARE(b.pose, 100.0);
    }

    // ---- The journal -------------------------------------------------------------------------

    void journalRecoversEditsAfterACrash()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("set.xml"));
        QString error;
        ImglabDataset d;
        d.name = QStringLiteral("set");
        d.images = {{QStringLiteral("a.png"), {}}, {QStringLiteral("b.png"), {}}};
        QVERIFY(d.save(path, &error));
        const QByteArray saved = readAll(path);
        ImglabBox rich = box(1, 2, 50, 22, "wifi_front");
        rich.ignore = true;
        rich.angle = 0.1 + 0.2;
        rich.gender = ImglabBox::Gender::Female;
        rich.parts = {{QStringLiteral("nose"), {3, 4}, {}}};
        rich.extras = {{QStringLiteral("colour"), QStringLiteral("red"), {}}};
        {
            DatasetDocument doc;
            QVERIFY2(doc.open(path, &error), qPrintable(error));
            QVERIFY(!DatasetDocument::hasRecoverableJournal(path));
            QSignalSpy boxes(&doc, &DatasetDocument::boxesChanged);
            QVERIFY2(doc.setBoxes(1, {rich}, &error), qPrintable(error));
            QCOMPARE(boxes.size(), 1);
            QCOMPARE(boxes[0][0].toInt(), 1);
            QVERIFY(doc.setBoxes(0, {box(5, 5, 10, 10)}, &error));
            QVERIFY(doc.setBoxes(0, {box(6, 6, 10, 10), box(7, 7, 3, 3)}, &error));
            QVERIFY(doc.setName(QStringLiteral("renamed"), &error));
            QVERIFY(doc.appendImages({{QStringLiteral("c.png"), {box(1, 1, 1, 1)}}}, &error));
            QVERIFY(doc.isModified());
            // The document goes away unsaved, as in a crash: the file is as it was.
        }
        QCOMPARE(readAll(path), saved);
        QVERIFY(DatasetDocument::hasRecoverableJournal(path));

        DatasetDocument doc;
        QVERIFY(doc.open(path, &error));
        QCOMPARE(doc.recover(&error), 5);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QVERIFY(doc.isModified());
        QCOMPARE(doc.dataset().name, QStringLiteral("renamed"));
        QCOMPARE(doc.imageCount(), 3);
        QCOMPARE(doc.image(0).boxes.size(), size_t(2));
        QCOMPARE(doc.image(0).boxes[1].rect, cv::Rect(7, 7, 3, 3));
        QVERIFY(doc.image(1).boxes[0] == rich);
        QCOMPARE(doc.image(2).file, QStringLiteral("c.png"));
        QCOMPARE(doc.imagePath(2), dir.filePath(QStringLiteral("c.png")));

        QVERIFY(doc.save(&error));
        QVERIFY(!QFile::exists(DatasetJournal::journalPath(path)));
        QVERIFY(!DatasetDocument::hasRecoverableJournal(path));
        QVERIFY(!doc.isModified());
        const auto back = ImglabDataset::load(path, &error);
        QVERIFY(back && *back == doc.dataset());
    }

    void journalCutShortByACrash()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("set.xml"));
        QString error;
        ImglabDataset d;
        d.images = {{QStringLiteral("a.png"), {}}};
        QVERIFY(d.save(path, &error));
        {
            DatasetDocument doc;
            QVERIFY(doc.open(path, &error));
            QVERIFY(doc.setBoxes(0, {box(1, 1, 10, 10)}, &error));
            QVERIFY(doc.setBoxes(0, {box(2, 2, 10, 10)}, &error));
        }
        // The crash came while the third edit was written: half of its line is on the disk.
        const QString journal = DatasetJournal::journalPath(path);
        QFile f(journal);
        QVERIFY(f.open(QIODevice::Append));
        f.write("{\"op\":\"image\",\"index\":0,\"image\":{\"file\":\"a.png\",\"boxes\":[{\"lef");
        f.close();

        DatasetDocument doc;
        QVERIFY(doc.open(path, &error));
        QVERIFY(DatasetDocument::hasRecoverableJournal(path));
        QCOMPARE(doc.recover(&error), 2);
        QCOMPARE(error,
            journal
                + QStringLiteral(":4: cut short (a crash while it was written); "
                                 "the 2 edits before it are recovered"));
        QCOMPARE(doc.image(0).boxes[0].rect, cv::Rect(2, 2, 10, 10));
        // The next edit starts on a clean line: a second recovery reads all three.
        QVERIFY(doc.setBoxes(0, {box(4, 4, 10, 10)}, &error));
        DatasetDocument again;
        QVERIFY(again.open(path, &error));
        QCOMPARE(again.recover(&error), 3);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QCOMPARE(again.image(0).boxes[0].rect, cv::Rect(4, 4, 10, 10));
    }

    void journalDamagedInTheMiddle()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("set.xml"));
        QString error;
        ImglabDataset d;
        d.images = {{QStringLiteral("a.png"), {}}};
        QVERIFY(d.save(path, &error));
        const QString journal = DatasetJournal::journalPath(path);
        writeAll(journal,
            "{\"tandemDatasetJournal\":1,\"dataset\":\"set.xml\"}\n"
            "{\"op\":\"image\",\"index\":0,\"image\":{\"file\":\"a.png\",\"boxes\":[{\"left\":1,"
            "\"top\":2,\"width\":3,\"height\":4}]}}\n"
            "{\"op\":\"image\",\"index\":7,\"image\":{\"file\":\"x.png\",\"boxes\":[]}}\n"
            "{\"op\":\"name\",\"value\":\"never\"}\n");
        DatasetDocument doc;
        QVERIFY(doc.open(path, &error));
        QCOMPARE(doc.recover(&error), 1);
        QVERIFY2(error.startsWith(journal
                     + QStringLiteral(":3: an edit of image 7, which the "
                                      "dataset (1 images) lacks")),
            qPrintable(error));
        QCOMPARE(doc.image(0).boxes[0].rect, cv::Rect(1, 2, 3, 4));
        QVERIFY(doc.dataset().name.isEmpty());
        QVERIFY(QFile::exists(journal + QStringLiteral(".damaged")));
    }

    void newDatasetRecoveredBeforeItsFirstSave()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("new.xml"));
        QString error;
        {
            DatasetDocument doc;
            ImglabDataset d;
            d.name = QStringLiteral("fresh");
            d.images = {{QStringLiteral("f/0.png"), {}}, {QStringLiteral("f/1.png"), {}}};
            QVERIFY(doc.create(path, d, &error));
            QVERIFY(doc.setBoxes(1, {box(1, 2, 3, 4)}, &error));
        }
        QVERIFY(!QFile::exists(path));
        QVERIFY(DatasetDocument::hasRecoverableJournal(path));
        DatasetDocument doc;
        QVERIFY2(doc.open(path, &error), qPrintable(error));
        QCOMPARE(doc.recover(&error), 4); // name, comment, the images, the boxes
        QCOMPARE(doc.dataset().name, QStringLiteral("fresh"));
        QCOMPARE(doc.imageCount(), 2);
        QCOMPARE(doc.image(1).boxes[0].rect, cv::Rect(1, 2, 3, 4));
    }

    void undecidedJournalIsSetAsideNotMixed()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("set.xml"));
        QString error;
        ImglabDataset d;
        d.images = {{QStringLiteral("a.png"), {}}};
        QVERIFY(d.save(path, &error));
        {
            DatasetDocument doc;
            QVERIFY(doc.open(path, &error));
            QVERIFY(doc.setBoxes(0, {box(1, 1, 1, 1)}, &error));
        }
        DatasetDocument doc;
        QVERIFY(doc.open(path, &error));
        QVERIFY(doc.setBoxes(0, {box(9, 9, 9, 9)}, &error)); // neither recovered nor dropped
        const QString journal = DatasetJournal::journalPath(path);
        QVERIFY(QFile::exists(journal + QStringLiteral(".old")));
        DatasetDocument again;
        QVERIFY(again.open(path, &error));
        QCOMPARE(again.recover(&error), 1);
        QCOMPARE(again.image(0).boxes[0].rect, cv::Rect(9, 9, 9, 9));
        again.discardJournal();
        QVERIFY(!DatasetDocument::hasRecoverableJournal(path));
    }

    void journalIsWrittenBeforeTheEditShows()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("set.xml"));
        QString error;
        ImglabDataset d;
        d.images = {{QStringLiteral("a.png"), {}}};
        QVERIFY(d.save(path, &error));
        DatasetDocument doc;
        QVERIFY(doc.open(path, &error));
        const QString journal = DatasetJournal::journalPath(path);
        bool journalledFirst = false;
        connect(&doc, &DatasetDocument::boxesChanged, this,
            [&] { journalledFirst = readAll(journal).contains("\"left\":42"); });
        QVERIFY(doc.setBoxes(0, {box(42, 1, 1, 1)}, &error));
        QVERIFY(journalledFirst);
        // A journal that cannot be written (its folder is gone): the edit is refused and
        // nothing changes.
        DatasetDocument stuck;
        const QString gone = dir.filePath(QStringLiteral("gone/set.xml"));
        ImglabDataset fresh;
        fresh.images = {{QStringLiteral("a.png"), {}}};
        QVERIFY(!stuck.create(gone, fresh, &error));
        QVERIFY2(error.startsWith(DatasetJournal::journalPath(gone)), qPrintable(error));
        QCOMPARE(stuck.imageCount(), 0);
    }

    // ---- Datasets from images and videos ------------------------------------------------------

    void imageSizesFromHeaders()
    {
        QTemporaryDir dir;
        const cv::Mat image(37, 53, CV_8UC3, cv::Scalar(1, 2, 3));
        for (const char* ext : {"png", "jpg", "bmp", "ppm", "tif"}) {
            const QString path = dir.filePath(QStringLiteral("i.") + QLatin1String(ext));
            QVERIFY(cv::imwrite(path.toStdString(), image));
            const auto size = readImageSize(path);
            QVERIFY2(size, ext);
            QCOMPARE(*size, cv::Size(53, 37));
        }
        QCOMPARE(readImageSize(test::opencvData(QStringLiteral("messi5.jpg"))), cv::Size(548, 342));
        writeAll(dir.filePath(QStringLiteral("no.png")), "not an image");
        QVERIFY(!readImageSize(dir.filePath(QStringLiteral("no.png"))));
    }

    void datasetFromAFolder()
    {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("shots")));
        const QStringList names{
            QStringLiteral("b.png"), QStringLiteral("a.jpg"), QStringLiteral("c.png")};
        for (int i = 0; i < names.size(); ++i) {
            const cv::Mat image(10 + i, 20 + i, CV_8UC3, cv::Scalar::all(i * 50));
            QVERIFY(cv::imwrite(
                dir.filePath(QStringLiteral("shots/") + names[i]).toStdString(), image));
        }
        writeAll(dir.filePath(QStringLiteral("shots/notes.txt")), "not an image");
        QString error;
        const QString datasetPath = dir.filePath(QStringLiteral("set.xml"));
        const auto d
            = datasetFromImageFolder(dir.filePath(QStringLiteral("shots")), datasetPath, &error);
        QVERIFY2(d, qPrintable(error));
        QCOMPARE(d->images.size(), size_t(3));
        QCOMPARE(d->images[0].file, QStringLiteral("shots/a.jpg"));
        QCOMPARE(d->images[0].width, 21);
        QCOMPARE(d->images[0].height, 11);
        QCOMPARE(d->images[1].file, QStringLiteral("shots/b.png"));
        QCOMPARE(d->images[2].file, QStringLiteral("shots/c.png"));
        QCOMPARE(d->images[2].width, 22);
        QVERIFY(!datasetFromImageFolder(dir.filePath(QStringLiteral("none")), datasetPath, &error));
        QVERIFY(error.contains(QStringLiteral("none")));
    }

    void datasetFromAVideo()
    {
        QTemporaryDir dir;
        const QString video = test::opencvData(QStringLiteral("vtest.avi"));
        QString error;
        VideoImportOptions o;
        o.every = 100;
        const auto d = datasetFromVideo(video, dir.path(), o, &error);
        QVERIFY2(d, qPrintable(error));
        cv::VideoCapture capture(video.toStdString());
        const int frames = int(capture.get(cv::CAP_PROP_FRAME_COUNT));
        QVERIFY(frames > 700);
        QCOMPARE(int(d->images.size()), (frames + 99) / 100);
        QCOMPARE(d->images[0].file, QStringLiteral("frames/000000.png"));
        QCOMPARE(d->images[1].file, QStringLiteral("frames/000100.png"));
        QCOMPARE(d->images[0].width, 768);
        QCOMPARE(d->images[0].height, 576);
        // The PNG of frame 100 is frame 100 of the video, pixel for pixel.
        cv::Mat frame;
        for (int i = 0; i <= 100; ++i) {
            QVERIFY(capture.read(frame));
        }
        const cv::Mat png = cv::imread(dir.filePath(d->images[1].file).toStdString());
        QCOMPARE(png.size(), frame.size());
        QCOMPARE(cv::norm(png, frame, cv::NORM_INF), 0.0);
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("frames/000001.png"))));
        QVERIFY(QDir(dir.filePath(QStringLiteral("frames")))
                    .entryList({QStringLiteral("*.part.png")})
                    .isEmpty());

        o.every = 1;
        o.maxFrames = 3;
        const auto first = datasetFromVideo(video, dir.filePath(QStringLiteral("b")), o, &error);
        QVERIFY(first);
        QCOMPARE(first->images.size(), size_t(3));
        QCOMPARE(first->images[2].file, QStringLiteral("frames/000002.png"));

        QVERIFY(
            !datasetFromVideo(dir.filePath(QStringLiteral("nothing.avi")), dir.path(), o, &error));
        QVERIFY(error.contains(QStringLiteral("nothing.avi")));
    }

    // ---- Pascal VOC and YOLO ------------------------------------------------------------------

    void vocCoordinatesAndRoundTrip()
    {
        QTemporaryDir dir;
        const QString datasetPath = dir.filePath(QStringLiteral("set.xml"));
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("images")));
        QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("images/b.png")).toStdString(),
            cv::Mat(30, 40, CV_8UC3, cv::Scalar::all(9))));
        ImglabDataset d;
        d.name = QStringLiteral("voc");
        ImglabImage a{QStringLiteral("images/a.png"), {}, 640, 480};
        ImglabBox b1 = box(10, 20, 50, 22, "wifi_front");
        b1.difficult = true;
        b1.truncated = true;
        ImglabBox b2 = box(0, 0, 1, 1);
        b2.ignore = true;
        b2.occluded = true;
        a.boxes = {b1, b2};
        ImglabImage b{
            QStringLiteral("images/b.png"), {box(3, 4, 5, 6, "wifi_side")}}; // size from the PNG
        d.images = {a, b};
        ConvertReport report;
        QString error;
        const QString voc = dir.filePath(QStringLiteral("voc"));
        QVERIFY2(exportVoc(d, datasetPath, voc, &report, &error), qPrintable(error));
        QCOMPARE(report.images, 2);
        QCOMPARE(report.boxes, 3);
        const QByteArray xml = readAll(voc + QStringLiteral("/a.xml"));
        // left 10, width 50: pixels 10..59 from 0, i.e. 11..60 from 1, both inclusive.
        QVERIFY2(xml.contains("<xmin>11</xmin>\n      <ymin>21</ymin>\n      <xmax>60</xmax>\n"
                              "      <ymax>42</ymax>"),
            xml.constData());
        QVERIFY(xml.contains("<filename>a.png</filename>"));
        QVERIFY(xml.contains("<width>640</width>"));
        QVERIFY(xml.contains("<difficult>1</difficult>"));
        QVERIFY(xml.contains("<name>object</name>")); // no label
        QVERIFY(xml.contains("<ignore>1</ignore>"));
        // a 1-pixel box at 0,0 is the pixel 1,1
        QVERIFY(xml.contains("<xmin>1</xmin>\n      <ymin>1</ymin>\n      <xmax>1</xmax>"));
        QVERIFY(readAll(voc + QStringLiteral("/b.xml")).contains("<width>40</width>"));

        QCOMPARE(detectDatasetFormat(voc), DatasetFormat::Voc);
        const auto back = importVoc(voc, datasetPath, &report, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->images.size(), size_t(2));
        QCOMPARE(back->images[0].file, QStringLiteral("images/a.png"));
        QCOMPARE(back->images[0].width, 640);
        QVERIFY(back->images[0].boxes == a.boxes);
        QCOMPARE(back->images[1].boxes[0].rect, cv::Rect(3, 4, 5, 6));
        QCOMPARE(back->images[1].height, 30);
    }

    void vocWrittenByHand()
    {
        // The VOC layout: Annotations/ and JPEGImages/, coordinates as some tools write them.
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("VOC/Annotations")));
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("VOC/JPEGImages")));
        QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("VOC/JPEGImages/000001.jpg")).toStdString(),
            cv::Mat(100, 200, CV_8UC3, cv::Scalar::all(0))));
        writeAll(dir.filePath(QStringLiteral("VOC/Annotations/000001.xml")),
            "<annotation><folder>VOC2007</folder><filename>000001.jpg</filename>"
            "<size><width>200</width><height>100</height><depth>3</depth></size>"
            "<object><name>dog</name><pose>Left</pose><truncated>1</truncated>"
            "<difficult>0</difficult><bndbox><xmin>48.0</xmin><ymin>2</ymin><xmax>195</xmax>"
            "<ymax>100</ymax></bndbox><part><name>head</name><bndbox><xmin>1</xmin><ymin>1</ymin>"
            "<xmax>2</xmax><ymax>2</ymax></bndbox></part></object></annotation>");
        writeAll(dir.filePath(QStringLiteral("VOC/Annotations/000002.xml")),
            "<annotation><filename>x.jpg</filename>\n<object><name>cat</name><bndbox><xmin>1</xmin>"
            "<ymin>2</ymin><xmax>3</xmax></bndbox></object></annotation>");
        const QString datasetPath = dir.filePath(QStringLiteral("set.xml"));
        ConvertReport report;
        QString error;
        QCOMPARE(detectDatasetFormat(dir.filePath(QStringLiteral("VOC"))), DatasetFormat::Voc);
        QVERIFY(!importVoc(dir.filePath(QStringLiteral("VOC")), datasetPath, &report, &error));
        QCOMPARE(error,
            dir.filePath(QStringLiteral("VOC/Annotations/000002.xml"))
                + QStringLiteral(
                    ":2:93: <object> without a complete <bndbox> (xmin, ymin, xmax, ymax)"));
        QFile::remove(dir.filePath(QStringLiteral("VOC/Annotations/000002.xml")));
        const auto d = importVoc(dir.filePath(QStringLiteral("VOC")), datasetPath, &report, &error);
        QVERIFY2(d, qPrintable(error));
        QCOMPARE(d->images[0].file, QStringLiteral("VOC/JPEGImages/000001.jpg"));
        const ImglabBox& b = d->images[0].boxes.at(0);
        QCOMPARE(d->images[0].boxes.size(), size_t(1)); // the head part is not a box
        QCOMPARE(b.rect, cv::Rect(47, 1, 148, 99));     // 48..195 and 2..100 from 1
        QCOMPARE(b.label, QStringLiteral("dog"));
        QVERIFY(b.truncated && !b.difficult);
    }

    void yoloNormalisedAndRoundTrip()
    {
        QTemporaryDir dir;
        const QString datasetPath = dir.filePath(QStringLiteral("set.xml"));
        QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("a.png")).toStdString(),
            cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0))));
        QVERIFY(cv::imwrite(dir.filePath(QStringLiteral("b.jpg")).toStdString(),
            cv::Mat(100, 200, CV_8UC3, cv::Scalar::all(0))));
        ImglabDataset d;
        ImglabImage a{QStringLiteral("a.png"),
            {box(10, 20, 50, 22, "wifi_front"), box(600, 400, 40, 80, "wifi_side")}};
        ImglabBox ignored = box(1, 1, 5, 5, "wifi_front");
        ignored.ignore = true;
        a.boxes.push_back(ignored);
        ImglabImage b{QStringLiteral("b.jpg"), {box(0, 0, 200, 100)}}; // no label, the whole image
        d.images = {a, b};
        ConvertReport report;
        QString error;
        const QString yolo = dir.filePath(QStringLiteral("yolo"));
        QVERIFY2(exportYolo(d, datasetPath, yolo, &report, &error), qPrintable(error));
        QCOMPARE(report.boxes, 3);
        QCOMPARE(report.boxesLeftOut, 1);
        QCOMPARE(readAll(yolo + QStringLiteral("/classes.txt")),
            QByteArray("wifi_front\nwifi_side\nobject\n"));
        // centre (10 + 25, 20 + 11) = (35, 31) over 640x480; size 50x22 over 640x480.
        QCOMPARE(readAll(yolo + QStringLiteral("/a.txt")),
            QByteArray("0 0.054688 0.064583 0.078125 0.045833\n"
                       "1 0.968750 0.916667 0.062500 0.166667\n"));
        QCOMPARE(readAll(yolo + QStringLiteral("/b.txt")),
            QByteArray("2 0.500000 0.500000 1.000000 1.000000\n"));
        QCOMPARE(detectDatasetFormat(yolo), DatasetFormat::Yolo);
        const auto back = importYolo(yolo, datasetPath, &report, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->images.size(), size_t(2));
        QCOMPARE(back->images[0].file, QStringLiteral("a.png"));
        QCOMPARE(back->images[0].boxes.size(), size_t(2));
        QCOMPARE(back->images[0].boxes[0].rect, cv::Rect(10, 20, 50, 22));
        QCOMPARE(back->images[0].boxes[0].label, QStringLiteral("wifi_front"));
        QCOMPARE(back->images[0].boxes[1].rect, cv::Rect(600, 400, 40, 80));
        QCOMPARE(back->images[1].boxes[0].rect, cv::Rect(0, 0, 200, 100));
        QVERIFY(back->images[1].boxes[0].label.isEmpty());
        QCOMPARE(back->images[1].width, 200);

        // Without images.txt, the images beside the txt files; a bad line names its line.
        QFile::remove(yolo + QStringLiteral("/images.txt"));
        QFile::copy(dir.filePath(QStringLiteral("a.png")), yolo + QStringLiteral("/a.png"));
        const auto beside = importYolo(yolo, datasetPath, &report, &error);
        QVERIFY2(beside, qPrintable(error));
        QCOMPARE(beside->images.size(), size_t(1));
        QCOMPARE(beside->images[0].file, QStringLiteral("yolo/a.png"));
        writeAll(yolo + QStringLiteral("/a.txt"), "0 0.5 0.5 0.1 0.1\n7 0.5 0.5 0.1 0.1\n");
        QVERIFY(!importYolo(yolo, datasetPath, &report, &error));
        QCOMPARE(
            error, yolo + QStringLiteral("/a.txt:2: class '7' is not one of classes.txt's 0..2"));
    }
};

QTEST_APPLESS_MAIN(TestImglabDataset)
#include "testimglabdataset.moc"
