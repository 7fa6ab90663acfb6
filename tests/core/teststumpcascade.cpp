#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <QDir>
#include <QFile>
#include <QScopeGuard>
#include <QTemporaryDir>
#include <QTest>

#include "detection/stumpcascade.h"
#include "testsupport.h"

using namespace tandem;

namespace {

cv::Mat grey(const cv::Mat& bgr)
{
    cv::Mat g;
    cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
    return g;
}

} // namespace

class TestStumpCascade : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void rawHitsEqualOpenCv_data()
    {
        QTest::addColumn<QString>("cascade");
        QTest::addColumn<QString>("image");
        QTest::addColumn<double>("scaleFactor");
        QTest::addColumn<bool>("vectorised");
        // Upright and tilted features, square and oblong windows, 2- and 3-rectangle features.
        const char* cascades[] = {"haarcascade_frontalface_default.xml",
            "haarcascade_frontalface_alt.xml", "haarcascade_eye.xml", "haarcascade_fullbody.xml",
            "haarcascade_upperbody.xml", "haarcascade_frontalcatface_extended.xml",
            "haarcascade_smile.xml", "haarcascade_russian_plate_number.xml"};
        const char* images[] = {"messi5.jpg", "left02.jpg", "basketball1.png", "vtest.avi"};
        for (const char* c : cascades) {
            for (const char* i : images) {
                QTest::addRow("%s %s 1.1", c, i)
                    << QString::fromLatin1(c) << QString::fromLatin1(i) << 1.1 << true;
            }
        }
        // LBP: categorical stumps over multi-block codes.
        const char* lbp[] = {"lbpcascade_frontalface.xml", "lbpcascade_frontalface_improved.xml",
            "lbpcascade_profileface.xml", "lbpcascade_frontalcatface.xml",
            "lbpcascade_silverware.xml"};
        for (const char* c : lbp) {
            for (const char* i : images) {
                QTest::addRow("%s %s 1.1", c, i)
                    << QString::fromLatin1(c) << QString::fromLatin1(i) << 1.1 << false;
            }
        }
        QTest::addRow("lbp frontalface messi5 1/0.95")
            << QStringLiteral("lbpcascade_frontalface.xml") << QStringLiteral("messi5.jpg")
            << 1.0 / 0.95 << false;
        QTest::addRow("fullbody vtest 1/0.95") << QStringLiteral("haarcascade_fullbody.xml")
                                               << QStringLiteral("vtest.avi") << 1.0 / 0.95 << true;
        QTest::addRow("default messi5 1/0.95")
            << QStringLiteral("haarcascade_frontalface_default.xml") << QStringLiteral("messi5.jpg")
            << 1.0 / 0.95 << true;
        // The portable path, for CPUs without AVX2.
        QTest::addRow("portable fullbody vtest") << QStringLiteral("haarcascade_fullbody.xml")
                                                 << QStringLiteral("vtest.avi") << 1.1 << false;
        QTest::addRow("portable smile left02") << QStringLiteral("haarcascade_smile.xml")
                                               << QStringLiteral("left02.jpg") << 1.1 << false;
        QTest::addRow("portable default messi5")
            << QStringLiteral("haarcascade_frontalface_default.xml") << QStringLiteral("messi5.jpg")
            << 1.0 / 0.95 << false;
    }
    void rawHitsEqualOpenCv()
    {
        QFETCH(QString, cascade);
        QFETCH(QString, image);
        QFETCH(double, scaleFactor);
        QFETCH(bool, vectorised);
        StumpCascade::setVectorised(vectorised);
        const auto restore = qScopeGuard([] { StumpCascade::setVectorised(true); });
        if (vectorised && !StumpCascade::isVectorised()) {
            QSKIP("this CPU has no AVX2");
        }
        QCOMPARE(StumpCascade::isVectorised(), vectorised);
        const cv::Mat frame = image.endsWith(QLatin1String(".avi"))
            ? test::readFrames(image, 1).front()
            : test::readImage(image);
        const cv::Mat g = grey(frame);
        const QString path = cascade.startsWith(QLatin1String("lbp"))
            ? QDir(QStringLiteral(TANDEM_STOCK_LBP_DIR)).filePath(cascade)
            : test::stockCascade(cascade);
        StumpCascade mine;
        QString why;
        QVERIFY2(mine.load(path, &why), qPrintable(why));
        cv::CascadeClassifier theirs(path.toStdString());
        std::vector<cv::Rect> expected;
        theirs.detectMultiScale(g, expected, scaleFactor, 0);
        const std::vector<cv::Rect> got = mine.detectRaw(g, scaleFactor, {}, {});
        QCOMPARE(got.size(), expected.size());
        QCOMPARE(test::sorted(got), test::sorted(expected));
    }

    void repeatedCallsAndNewSizesReuseNothingStale()
    {
        // Buffers are kept between calls: two different images of one size (the buffers are
        // reused as they are), then another size (they are made anew), then the first again.
        StumpCascade mine;
        QVERIFY(mine.load(test::stockCascade(QStringLiteral("haarcascade_eye.xml"))));
        cv::CascadeClassifier theirs(
            test::stockCascade(QStringLiteral("haarcascade_eye.xml")).toStdString());
        const cv::Mat a = grey(test::readImage(QStringLiteral("left01.jpg")));
        const cv::Mat b = grey(test::readImage(QStringLiteral("left02.jpg")));
        QCOMPARE(a.size(), b.size());
        const cv::Mat small = grey(test::readImage(QStringLiteral("messi5.jpg")));
        int total = 0;
        for (const cv::Mat& g : {a, b, small, a}) {
            std::vector<cv::Rect> expected;
            theirs.detectMultiScale(g, expected, 1.1, 0);
            QCOMPARE(test::sorted(mine.detectRaw(g, 1.1, {}, {})), test::sorted(expected));
            total += int(expected.size());
        }
        QVERIFY(total > 20);
    }

    void keptBuffersGiveAFreshCascadesHitsAtTheEdges()
    {
        // The pyramid's buffers only grow: smaller regions are views into larger buffers, edge
        // padding included. Every region, searched after larger and smaller ones, gives the
        // hits a cascade that never searched before gives.
        const QString path = test::stockCascade(QStringLiteral("haarcascade_frontalface_alt.xml"));
        StumpCascade kept;
        QVERIFY(kept.load(path));
        const cv::Mat g = grey(test::readImage(QStringLiteral("messi5.jpg")));
        const cv::Rect whole(0, 0, g.cols, g.rows);
        struct Search
        {
            cv::Rect region;
            EdgePad pad;
        };
        // Messi's face is at (227, 93) 38x38: the second and third regions end across it, so
        // their padded edges hold windows on it (and the buffers, left from the whole frame,
        // hold the rest of it past those edges, which the padding must not read).
        const std::vector<Search> searches{
            {whole, {0.5, true, true, true, true}},
            {cv::Rect(0, 0, 246, 200), {0.5, false, false, true, true}},
            {cv::Rect(150, 0, 200, 112), {0.5, true, false, false, true}},
            {cv::Rect(150, 20, 200, 170), {}},
            {cv::Rect(g.cols - 300, g.rows - 220, 300, 220), {0.3, false, false, true, true}},
            {whole, {0.5, true, true, true, true}},
            {cv::Rect(0, 0, 246, 200), {0.5, false, false, true, true}},
        };
        int total = 0;
        int pastEdges = 0;
        for (const Search& s : searches) {
            StumpCascade fresh;
            QVERIFY(fresh.load(path));
            const cv::Mat view = g(s.region);
            const std::vector<cv::Rect> expected = fresh.detectRaw(view, 1.1, {}, {}, s.pad);
            QCOMPARE(
                test::sorted(kept.detectRaw(view, 1.1, {}, {}, s.pad)), test::sorted(expected));
            total += int(expected.size());
            for (const cv::Rect& r : expected) {
                pastEdges += s.region != whole
                    && (r.br().x > s.region.width || r.br().y > s.region.height);
            }
        }
        QVERIFY(total > 20);
        QVERIFY2(pastEdges > 0, "no window reached into a padded edge: the test tests nothing");
    }

    void refusesFeaturesOutsideTheWindow()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.xml"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        // A tilted rectangle reaching left of the window (x - h < 0).
        f.write("<?xml version=\"1.0\"?><opencv_storage><cascade><stageType>BOOST</stageType>"
                "<featureType>HAAR</featureType><height>10</height><width>10</width>"
                "<stages><_><maxWeakCount>1</maxWeakCount><stageThreshold>0</stageThreshold>"
                "<weakClassifiers><_><internalNodes>0 -1 0 0.5</internalNodes>"
                "<leafValues>-1 1</leafValues></_></weakClassifiers></_></stages>"
                "<features><_><rects><_>1 0 4 3 -1.</_><_>1 0 2 3 2.</_></rects>"
                "<tilted>1</tilted></_></features></cascade></opencv_storage>");
        f.close();
        StumpCascade c;
        QString why;
        QVERIFY(!c.load(path, &why));
        QVERIFY2(why.contains(QStringLiteral("outside the window")), qPrintable(why));
    }

    void sizeLimitsEqualOpenCv()
    {
        const cv::Mat g = grey(test::readImage(QStringLiteral("messi5.jpg")));
        StumpCascade mine;
        QVERIFY(mine.load(test::stockCascade(QStringLiteral("haarcascade_frontalface_alt.xml"))));
        cv::CascadeClassifier theirs(
            test::stockCascade(QStringLiteral("haarcascade_frontalface_alt.xml")).toStdString());
        std::vector<cv::Rect> expected;
        theirs.detectMultiScale(g(cv::Rect(150, 20, 200, 170)), expected, 1.0 / 0.95, 0, 0,
            cv::Size(30, 30), cv::Size(50, 50));
        QVERIFY(!expected.empty());
        QCOMPARE(test::sorted(mine.detectRaw(g(cv::Rect(150, 20, 200, 170)), 1.0 / 0.95,
                     cv::Size(30, 30), cv::Size(50, 50))),
            test::sorted(expected));
    }

    void integralsEqualOpenCv()
    {
        // Every plane, both paths, into planes wider than the image as the pyramid's are.
        const bool vectorised = StumpCascade::isVectorised();
        const auto restore = qScopeGuard([&] { StumpCascade::setVectorised(vectorised); });
        cv::RNG rng(7);
        for (const bool avx2 : {false, true}) {
            StumpCascade::setVectorised(avx2);
            for (int k = 0; k < 120; ++k) {
                const int w = 1 + rng.uniform(0, 100);
                const int h = 1 + rng.uniform(0, 80);
                cv::Mat image(h, w, CV_8UC1);
                // Saturated pixels too: the squared sums wrap around 32 bits in large images.
                rng.fill(image, cv::RNG::UNIFORM, k % 3 == 0 ? 250 : 0, 256);
                cv::Mat sum0, sq0, tilted0;
                cv::integral(image, sum0, sq0, tilted0, CV_32S, CV_32S);
                cv::Mat buffers(3 * (h + 1), w + 9, CV_32S, cv::Scalar(-1));
                cv::Mat sum = buffers(cv::Rect(0, 0, w + 1, h + 1));
                cv::Mat sq = buffers(cv::Rect(0, h + 1, w + 1, h + 1));
                cv::Mat tilted = buffers(cv::Rect(0, 2 * (h + 1), w + 1, h + 1));
                integralImages(image, sum, &sq, &tilted);
                QCOMPARE(cv::norm(sum, sum0, cv::NORM_INF), 0.0);
                QCOMPARE(cv::norm(sq, sq0, cv::NORM_INF), 0.0);
                QCOMPARE(cv::norm(tilted, tilted0, cv::NORM_INF), 0.0);
                cv::Mat sumOnly(h + 1, w + 1, CV_32S, cv::Scalar(-1));
                integralImages(image, sumOnly, nullptr, nullptr);
                QCOMPARE(cv::norm(sumOnly, sum0, cv::NORM_INF), 0.0);
            }
        }
        // A frame large enough for the squared sum to wrap.
        const cv::Mat white(480, 640, CV_8UC1, cv::Scalar(255));
        cv::Mat sum0, sq0, tilted0;
        cv::integral(white, sum0, sq0, tilted0, CV_32S, CV_32S);
        cv::Mat sum(481, 641, CV_32S), sq(481, 641, CV_32S), tilted(481, 641, CV_32S);
        integralImages(white, sum, &sq, &tilted);
        QCOMPARE(cv::norm(sq, sq0, cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(tilted, tilted0, cv::NORM_INF), 0.0);
    }

    void refusesWhatItDoesNotCover()
    {
        StumpCascade c;
        QString why;
        QVERIFY(!c.load(
            test::stockCascade(QStringLiteral("haarcascade_licence_plate_rus_16stages.xml")),
            &why));
        QVERIFY(
            !c.load(test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml")), &why));
        QVERIFY2(why.contains(QStringLiteral("stump")), qPrintable(why));
        QVERIFY(!c.isLoaded());
    }
};

QTEST_APPLESS_MAIN(TestStumpCascade)
#include "teststumpcascade.moc"
