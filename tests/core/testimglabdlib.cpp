// Tandem's imglab files against dlib 19.24 itself (Debian's libdlib-dev): dlib reads what Tandem
// writes with every field equal, and a file dlib writes goes through a Tandem load and save
// byte for byte.
#include <string>

#include <dlib/data_io/image_dataset_metadata.h>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/imglabdataset.h"

using namespace tandem;
namespace meta = dlib::image_dataset_metadata;

namespace {

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

std::string bytes(const QString& s)
{
    return s.toStdString(); // UTF-8, as dlib keeps it
}

/** Every field of a Tandem box equal to dlib's. */
void compareBox(const ImglabBox& t, const meta::box& d)
{
    QCOMPARE(long(t.rect.x), d.rect.left());
    QCOMPARE(long(t.rect.y), d.rect.top());
    QCOMPARE(long(t.rect.width), long(d.rect.width()));
    QCOMPARE(long(t.rect.height), long(d.rect.height()));
    QCOMPARE(bytes(t.label), d.label);
    QCOMPARE(t.ignore, d.ignore);
    QCOMPARE(t.difficult, d.difficult);
    QCOMPARE(t.truncated, d.truncated);
    QCOMPARE(t.occluded, d.occluded);
    // The doubles exactly, not with QCOMPARE's fuzzy equality.
    QVERIFY2(t.pose == d.pose, "pose");
    QVERIFY2(t.detectionScore == d.detection_score, "detection_score");
    QVERIFY2(t.angle == d.angle, "angle");
    QVERIFY2(t.age == d.age, "age");
    const meta::gender_t gender = t.gender == ImglabBox::Gender::Male ? meta::MALE
        : t.gender == ImglabBox::Gender::Female                       ? meta::FEMALE
                                                                      : meta::UNKNOWN;
    QCOMPARE(int(d.gender), int(gender));
    QCOMPARE(d.parts.size(), t.parts.size());
    for (const ImglabBox::Part& p : t.parts) {
        const auto it = d.parts.find(bytes(p.name));
        QVERIFY(it != d.parts.end());
        QCOMPARE(long(p.position.x), it->second.x());
        QCOMPARE(long(p.position.y), it->second.y());
    }
}

} // namespace

class TestImglabDlib : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void dlibReadsWhatTandemWrites()
    {
        ImglabDataset t;
        t.name = QStringLiteral("Tandem & dlib <test>");
        t.comment = QStringLiteral("\u00e9t\u00e9, \u4e2d\u6587");
        ImglabImage image;
        image.file = QStringLiteral("frames/caf\u00e9 000001.png");
        image.width = 768;
        image.height = 576;
        ImglabBox every;
        every.rect = cv::Rect(-3, 17, 50, 22);
        every.label = QStringLiteral("wifi_front");
        every.ignore = every.difficult = every.truncated = every.occluded = true;
        every.pose = 12.25;
        every.detectionScore = 0.1 + 0.2; // 17 digits: dlib's own writer would round it
        every.angle = -0.7853981633974483;
        every.age = 1e-9;
        every.gender = ImglabBox::Gender::Female;
        every.parts = {{QStringLiteral("tail"), {60, 30}, {}},
            {QStringLiteral("nose"), {-1, 2}, {}}, {QStringLiteral("\u00e9"), {5, 5}, {}}};
        every.extras = {{QStringLiteral("colour"), QStringLiteral("red"), {}},
            {QStringLiteral("note"), {}, QStringLiteral("<note>kept</note>")}};
        ImglabBox male;
        male.rect = cv::Rect(0, 0, 0, 0);
        male.gender = ImglabBox::Gender::Male;
        ImglabBox plain;
        plain.rect = cv::Rect(100, 200, 300, 400);
        image.boxes = {every, male, plain};
        ImglabImage bare;
        bare.file = QStringLiteral("/absolute/x.jpg");
        bare.width = 640; // without a height: dlib would drop it, Tandem keeps it
        t.images = {image, bare};

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("tandem.xml"));
        QString error;
        QVERIFY2(t.save(path, &error), qPrintable(error));
        meta::dataset d;
        try {
            meta::load_image_dataset_metadata(d, path.toStdString());
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        QCOMPARE(d.name, bytes(t.name));
        QCOMPARE(d.comment, bytes(t.comment));
        QCOMPARE(d.images.size(), size_t(2));
        QCOMPARE(d.images[0].filename, bytes(image.file));
        QCOMPARE(d.images[0].width, 768L);
        QCOMPARE(d.images[0].height, 576L);
        QCOMPARE(d.images[0].boxes.size(), size_t(3));
        for (size_t i = 0; i < 3; ++i) {
            compareBox(image.boxes[i], d.images[0].boxes[i]);
        }
        QCOMPARE(d.images[1].filename, bytes(bare.file));
        QCOMPARE(d.images[1].width, 640L);
        QCOMPARE(d.images[1].height, 0L);
        QVERIFY(d.images[1].boxes.empty());
    }

    void tandemSavesDlibsFileBackIdentically()
    {
        meta::dataset d;
        d.name = "written by dlib";
        d.comment = "every field";
        meta::image a("images/frame_0001.png");
        a.width = 640;
        a.height = 480;
        meta::box b(dlib::rectangle(10, 20, 59, 41));
        b.label = "wifi_side";
        b.difficult = b.truncated = b.occluded = b.ignore = true;
        b.pose = 3.5;
        b.detection_score = 0.987654321;
        b.angle = 1.0 / 3.0;
        b.age = 42;
        b.gender = meta::MALE;
        b.parts["left_wheel"] = dlib::point(12, 40);
        b.parts["antenna"] = dlib::point(30, 19);
        a.boxes.push_back(b);
        a.boxes.push_back(meta::box(dlib::rectangle(0, 0, 99, 9)));
        meta::box f(dlib::rectangle(5, 5, 5, 5));
        f.gender = meta::FEMALE;
        f.detection_score = -2e-12;
        a.boxes.push_back(f);
        d.images.push_back(a);
        d.images.push_back(meta::image("\xc3\xa9t\xc3\xa9/\xe4\xb8\xad.jpg")); // UTF-8 bytes
        d.images.push_back(meta::image("empty.png"));

        QTemporaryDir dir;
        const std::string dlibFile = dir.filePath(QStringLiteral("dlib.xml")).toStdString();
        meta::save_image_dataset_metadata(d, dlibFile);
        const QString path = QString::fromStdString(dlibFile);
        // dlib writes doubles with 6 digits: what its file holds is what dlib reads back.
        meta::dataset reread;
        meta::load_image_dataset_metadata(reread, dlibFile);
        QString error;
        const auto t = ImglabDataset::load(path, &error);
        QVERIFY2(t, qPrintable(error));
        QCOMPARE(t->images.size(), size_t(3));
        for (size_t i = 0; i < a.boxes.size(); ++i) {
            compareBox(t->images[0].boxes[i], reread.images[0].boxes[i]);
        }
        QCOMPARE(t->images[1].file, QStringLiteral("\u00e9t\u00e9/\u4e2d.jpg"));
        const QString again = dir.filePath(QStringLiteral("tandem.xml"));
        QVERIFY2(t->save(again, &error), qPrintable(error));
        QCOMPARE(readAll(again), readAll(path));
    }
};

QTEST_APPLESS_MAIN(TestImglabDlib)
#include "testimglabdlib.moc"
