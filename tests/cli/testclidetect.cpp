#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "testsupport.h"

using namespace tandem;

namespace {

test::ProcessRun cli(const QStringList& args, int timeoutMs = 120000)
{
    return test::runProcess(QStringLiteral(TANDEM_CLI), args, timeoutMs);
}

QString cascade(const char* name)
{
    return test::stockCascade(QString::fromLatin1(name));
}

const QString kHeader = QStringLiteral("frame,cascade,raw_hits,neighbours,x,y,width,height");

} // namespace

class TestCliDetect : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void csvOnAnImage()
    {
        const test::ProcessRun r = cli({QStringLiteral("detect"), QStringLiteral("--cascade"),
            cascade("haarcascade_frontalface_alt2.xml"), QStringLiteral("--cascade"),
            cascade("haarcascade_eye.xml"), QStringLiteral("--scale-factor"), QStringLiteral("1.1"),
            test::opencvData(QStringLiteral("messi5.jpg"))});
        QVERIFY(!r.crashed);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 3);
        QVERIFY(lines[0].startsWith(kHeader));
        const QStringList face = lines[1].split(QLatin1Char(','));
        QCOMPARE(face[0], QStringLiteral("0"));
        QCOMPARE(face[1], QStringLiteral("haarcascade_frontalface_alt2"));
        QVERIFY(face[3].toInt() > 3);
        const cv::Rect rep(face[4].toInt(), face[5].toInt(), face[6].toInt(), face[7].toInt());
        // messi5.jpg has two faces (detectMultiScale(1.1, 3) finds both): the representative
        // is one of them.
        const bool onAFace = (rep & cv::Rect(247, 66, 75, 75)).area() > 0.6 * 75 * 75
            || (rep & cv::Rect(226, 93, 39, 39)).area() > 0.6 * 39 * 39;
        QVERIFY2(onAFace, qPrintable(lines[1]));
        QCOMPARE(lines[2].split(QLatin1Char(','))[1], QStringLiteral("haarcascade_eye"));
    }

    void emptyRepresentativeWhenNoHit()
    {
        const test::ProcessRun r = cli({QStringLiteral("detect"), QStringLiteral("--cascade"),
            cascade("haarcascade_frontalface_alt2.xml"), QStringLiteral("--scale-factor"),
            QStringLiteral("1.2"), test::opencvData(QStringLiteral("gradient.png"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 2);
        QVERIFY2(lines[1].startsWith(QStringLiteral("0,haarcascade_frontalface_alt2,0,0,,,,,")),
            qPrintable(lines[1]));
    }

    void folderIsReadSortedWithStats()
    {
        QTemporaryDir dir;
        QFile::copy(
            test::opencvData(QStringLiteral("messi5.jpg")), dir.filePath(QStringLiteral("2.jpg")));
        QFile::copy(
            test::opencvData(QStringLiteral("box.png")), dir.filePath(QStringLiteral("1.png")));
        const test::ProcessRun r = cli({QStringLiteral("detect"), QStringLiteral("--cascade"),
            cascade("haarcascade_frontalface_alt2.xml"), QStringLiteral("--scale-factor"),
            QStringLiteral("1.2"), QStringLiteral("--stats"), dir.path()});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 3);
        // file, then partial (no hit reaches past the frame here).
        QVERIFY2(lines[1].endsWith(QStringLiteral(",1.png,0")), qPrintable(lines[1]));
        QVERIFY2(lines[2].endsWith(QStringLiteral(",2.jpg,0")), qPrintable(lines[2]));
        const QString last = r.err.trimmed().section(QLatin1Char('\n'), -1);
        static const QRegularExpression stats(
            QStringLiteral("^frames=2 detect_ms_mean=([0-9.]+) detect_ms_p95=[0-9.]+ "
                           "full_ms_mean=([0-9.]+) tracking_ms_mean=([0-9.]+) full_frames=2$"));
        const QRegularExpressionMatch m = stats.match(last);
        QVERIFY2(m.hasMatch(), qPrintable(last));
        // Neither frame follows a hit: both are full searches, none tracks.
        QCOMPARE(m.captured(2), m.captured(1));
        QCOMPARE(m.captured(3), QStringLiteral("0.000"));
    }

    void noTrackingRawHitsEqualDetectMultiScale()
    {
        const int frames = 2;
        const test::ProcessRun r = cli({QStringLiteral("detect"), QStringLiteral("--cascade"),
            cascade("haarcascade_fullbody.xml"), QStringLiteral("--no-tracking"),
            // Windows inside the frame, as detectMultiScale's.
            QStringLiteral("--edge-reach"), QStringLiteral("0"), QStringLiteral("--max-frames"),
            QString::number(frames), QStringLiteral("--format"), QStringLiteral("json"),
            test::opencvData(QStringLiteral("vtest.avi"))});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), frames);

        const auto video = test::readFrames(QStringLiteral("vtest.avi"), frames);
        cv::CascadeClassifier direct(cascade("haarcascade_fullbody.xml").toStdString());
        for (int f = 0; f < frames; ++f) {
            const QJsonObject obj = QJsonDocument::fromJson(lines[f].toUtf8()).object();
            QCOMPARE(obj[QStringLiteral("frame")].toInt(), f);
            QCOMPARE(obj[QStringLiteral("search")][QStringLiteral("mode")].toString(),
                QStringLiteral("full"));
            const QJsonArray raw
                = obj[QStringLiteral("cascades")][0][QStringLiteral("raw_hits")].toArray();
            std::vector<cv::Rect> got;
            for (const QJsonValue& v : raw) {
                const QJsonArray a = v.toArray();
                got.emplace_back(a[0].toInt(), a[1].toInt(), a[2].toInt(), a[3].toInt());
            }
            cv::Mat grey;
            cv::cvtColor(video[size_t(f)], grey, cv::COLOR_BGR2GRAY);
            std::vector<cv::Rect> expected;
            direct.detectMultiScale(grey, expected, 1.0 / 0.95, 0);
            QVERIFY(expected.size() > 10);
            QCOMPARE(got, test::sorted(expected));
        }
    }

    void bothEvaluatorsPrintTheSameRows()
    {
        QStringList args{QStringLiteral("detect"), QStringLiteral("--cascade"),
            cascade("haarcascade_frontalface_default.xml"), QStringLiteral("--cascade"),
            cascade("haarcascade_eye.xml"), QStringLiteral("--no-tracking"),
            // OpenCV's windows stay inside the frame: Tandem's too, for the same rows.
            QStringLiteral("--edge-reach"), QStringLiteral("0"),
            test::opencvData(QStringLiteral("messi5.jpg"))};
        const test::ProcessRun own = cli(args);
        args << QStringLiteral("--evaluator") << QStringLiteral("opencv");
        const test::ProcessRun opencv = cli(args);
        QVERIFY2(own.exitCode == 0 && opencv.exitCode == 0, qPrintable(own.err + opencv.err));
        QCOMPARE(own.out.count(QLatin1Char('\n')), 3);
        QCOMPARE(own.out, opencv.out);
    }

    void withoutACascadeOptionTheShippedCascades()
    {
        // The build stages the shipped cascades beside tandem-cli (share/tandem/cascades), the
        // place an install puts them: the same rows as the checkout's cascades named.
        const QString image = test::opencvData(QStringLiteral("messi5.jpg"));
        const test::ProcessRun shipped = cli({QStringLiteral("detect"), image});
        const test::ProcessRun named = cli({QStringLiteral("detect"),
            QStringLiteral("--cascades-dir"), QStringLiteral(TANDEM_CASCADES_DIR), image});
        QVERIFY2(shipped.exitCode == 0 && named.exitCode == 0, qPrintable(shipped.err + named.err));
        QCOMPARE(shipped.out, named.out);
        const QStringList lines = shipped.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 6);
        QVERIFY2(lines[1].startsWith(QStringLiteral("0,wifi_all,")), qPrintable(lines[1]));
    }

    void badInputs_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("mention");
        const QString eye = cascade("haarcascade_eye.xml");
        const QString image = test::opencvData(QStringLiteral("messi5.jpg"));
        const QString d = QStringLiteral("detect");
        const QString c = QStringLiteral("--cascade");
        QTest::newRow("missing image")
            << QStringList{d, c, eye, QStringLiteral("/nonexistent/x.png")}
            << QStringLiteral("/nonexistent/x.png");
        QTest::newRow("undecodable image")
            << QStringList{d, c, eye, test::testData(QStringLiteral("not_an_image.png"))}
            << QStringLiteral("not a decodable image");
        QTest::newRow("bad video")
            << QStringList{d, c, eye, test::testData(QStringLiteral("not_a_video.avi"))}
            << QStringLiteral("not_a_video.avi");
        QTest::newRow("closed stream")
            << QStringList{d, c, eye, QStringLiteral("http://127.0.0.1:9/?action=stream")}
            << QStringLiteral("http://127.0.0.1:9/?action=stream");
        QTemporaryDir empty;
        empty.setAutoRemove(false);
        QTest::newRow("empty folder")
            << QStringList{d, c, eye, empty.path()} << QStringLiteral("holds no image");
        QTest::newRow("missing cascade")
            << QStringList{d, c, QStringLiteral("/nonexistent/wifi_all.xml"), image}
            << QStringLiteral("/nonexistent/wifi_all.xml");
        QTest::newRow("malformed cascade") << QStringList{d, c, eye, c,
            test::testData(QStringLiteral("malformed_cascade.xml")), image}
                                           << QStringLiteral("malformed_cascade.xml");
        QTest::newRow("bad scale factor") << QStringList{d, c, eye,
            QStringLiteral("--scale-factor"), QStringLiteral("0.95"), image}
                                          << QStringLiteral("--scale-factor");
        QTest::newRow("bad min size")
            << QStringList{d, c, eye, QStringLiteral("--min-size"), QStringLiteral("50"), image}
            << QStringLiteral("WxH");
        QTest::newRow("bad percentage") << QStringList{d, c, eye,
            QStringLiteral("--min-percentage"), QStringLiteral("150"), image}
                                        << QStringLiteral("--min-percentage");
        QTest::newRow("bad neighbours") << QStringList{d, c, eye,
            QStringLiteral("--min-neighbours"), QStringLiteral("x"), image}
                                        << QStringLiteral("--min-neighbours");
        QTest::newRow("bad format")
            << QStringList{d, c, eye, QStringLiteral("--format"), QStringLiteral("xml"), image}
            << QStringLiteral("--format");
        QTest::newRow("no input") << QStringList{d, c, eye} << QStringLiteral("INPUT");
        QTest::newRow("bad evaluator")
            << QStringList{d, c, eye, QStringLiteral("--evaluator"), QStringLiteral("gpu"), image}
            << QStringLiteral("--evaluator");
        QTest::newRow("bad bank search") << QStringList{d, c, eye, QStringLiteral("--bank-search"),
            QStringLiteral("some"), image}
                                         << QStringLiteral("--bank-search");
        QTest::newRow("bad edge reach") << QStringList{d, c, eye, QStringLiteral("--edge-reach"),
            QStringLiteral("2"), image} << QStringLiteral("--edge-reach");
        QTest::newRow("unknown option") << QStringList{d, c, eye, QStringLiteral("--frobnicate"),
            image} << QStringLiteral("frobnicate");
    }
    void badInputs()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, mention);
        const test::ProcessRun r = cli(args, 30000);
        const QString problem = test::refusalProblem(r, mention);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        // One clear message: a short error, not a dump.
        QVERIFY2(r.err.count(QLatin1Char('\n')) <= 6, qPrintable(r.err));
    }
};

QTEST_APPLESS_MAIN(TestCliDetect)
#include "testclidetect.moc"
