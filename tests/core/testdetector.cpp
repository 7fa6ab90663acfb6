#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <QTest>

#include "detection/autogain.h"
#include "detection/detector.h"
#include "detection/neighbours.h"
#include "testsupport.h"

using namespace tandem;

namespace {

CascadeBank bankOf(const QStringList& names)
{
    CascadeBank bank;
    for (const QString& n : names) {
        bank.load(test::stockCascade(n));
    }
    return bank;
}

void compareDetections(const FrameDetection& a, const FrameDetection& b)
{
    QCOMPARE(a.cascades.size(), b.cascades.size());
    for (size_t i = 0; i < a.cascades.size(); ++i) {
        QCOMPARE(a.cascades[i].rawHits, b.cascades[i].rawHits);
        QCOMPARE(a.cascades[i].neighbours, b.cascades[i].neighbours);
        QCOMPARE(a.cascades[i].representative, b.cascades[i].representative);
    }
    QCOMPARE(a.decision.selected, b.decision.selected);
    QCOMPARE(a.decision.hit, b.decision.hit);
    QCOMPARE(a.decision.location, b.decision.location);
}

} // namespace

class TestDetector : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void autoGainBrightensOnlyDarkFrames()
    {
        // Grey levels 0..79, one pixel each of 8000: the 99th percentile is 79, the gain
        // 255 / 79.
        cv::Mat dark(80, 100, CV_8UC1);
        for (int y = 0; y < dark.rows; ++y) {
            for (int x = 0; x < dark.cols; ++x) {
                dark.at<uchar>(y, x) = uchar((y * dark.cols + x) % 80);
            }
        }
        const cv::Mat gained = autoGained(dark);
        QCOMPARE(gained.at<uchar>(0, 40), uchar(cvRound(40 * 255.0 / 79)));
        QCOMPARE(gained.at<uchar>(0, 79), uchar(255));
        // At most 4x: a nearly black frame is not blown up into noise.
        const cv::Mat black(10, 10, CV_8UC1, cv::Scalar(20));
        QCOMPARE(autoGained(black).at<uchar>(0, 0), uchar(80));
        // A frame bright enough already is the same frame.
        cv::Mat bright = dark.clone();
        bright.at<uchar>(0, 0) = 250;
        bright.rowRange(0, 2).setTo(255);
        const cv::Mat same = autoGained(bright);
        QVERIFY(same.data == bright.data);
    }

    void fullSearchRawHitsEqualDetectMultiScale()
    {
        // The first frames of vtest.avi: Tandem's raw hits of haarcascade_fullbody are exactly
        // those of a direct detectMultiScale(minNeighbors = 0) call.
        const auto frames = test::readFrames(QStringLiteral("vtest.avi"), 3);
        QCOMPARE(int(frames.size()), 3);
        SearchOptions search;
        search.tracking = false;
        search.edgeReach = 0; // windows inside the frame, as OpenCV's
        Detector detector(bankOf({QStringLiteral("haarcascade_fullbody.xml")}), search);
        cv::CascadeClassifier direct(
            test::stockCascade(QStringLiteral("haarcascade_fullbody.xml")).toStdString());
        for (const cv::Mat& frame : frames) {
            const FrameDetection result = detector.detect(frame);
            QCOMPARE(result.mode, SearchMode::Full);
            QCOMPARE(result.searchRegion, cv::Rect(0, 0, frame.cols, frame.rows));
            cv::Mat grey;
            cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
            std::vector<cv::Rect> expected;
            direct.detectMultiScale(grey, expected, 1.0 / 0.95, 0);
            QVERIFY(expected.size() > 10);
            QCOMPARE(result.cascades[0].rawHits, test::sorted(expected));
            const NeighbourGroup g = groupNeighbours(test::sorted(expected), 0.2);
            QCOMPARE(result.cascades[0].neighbours, g.neighbours);
            QCOMPARE(result.cascades[0].representative, g.representative);
        }
    }

    void concurrentEqualsOneByOne()
    {
        const QStringList names{QStringLiteral("haarcascade_frontalface_default.xml"),
            QStringLiteral("haarcascade_frontalface_alt2.xml"),
            QStringLiteral("haarcascade_profileface.xml"), QStringLiteral("haarcascade_eye.xml"),
            QStringLiteral("haarcascade_fullbody.xml")};
        SearchOptions concurrent;
        concurrent.tracking = false;
        concurrent.scaleFactor = 1.1;
        SearchOptions sequential = concurrent;
        sequential.concurrent = false;
        Detector a(bankOf(names), concurrent);
        Detector b(bankOf(names), sequential);
        std::vector<cv::Mat> frames{test::readImage(QStringLiteral("messi5.jpg")),
            test::readImage(QStringLiteral("left01.jpg"))};
        for (const cv::Mat& f : test::readFrames(QStringLiteral("vtest.avi"), 1)) {
            frames.push_back(f);
        }
        int totalHits = 0;
        for (const cv::Mat& frame : frames) {
            const FrameDetection ra = a.detect(frame);
            const FrameDetection rb = b.detect(frame);
            compareDetections(ra, rb);
            for (const auto& c : ra.cascades) {
                totalHits += int(c.rawHits.size());
            }
        }
        QVERIFY(totalHits > 50);
    }

    void greyInputAndEqualisation()
    {
        const cv::Mat colour = test::readImage(QStringLiteral("messi5.jpg"));
        cv::Mat grey;
        cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
        SearchOptions search;
        search.tracking = false;
        search.scaleFactor = 1.1;
        Detector fromColour(bankOf({QStringLiteral("haarcascade_frontalface_alt2.xml")}), search);
        Detector fromGrey(bankOf({QStringLiteral("haarcascade_frontalface_alt2.xml")}), search);
        compareDetections(fromColour.detect(colour), fromGrey.detect(grey));

        search.equalizeHistogram = true;
        Detector equalised(bankOf({QStringLiteral("haarcascade_frontalface_alt2.xml")}), search);
        cv::Mat eq;
        cv::equalizeHist(grey, eq);
        cv::CascadeClassifier direct(
            test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml")).toStdString());
        std::vector<cv::Rect> expected;
        direct.detectMultiScale(eq, expected, 1.1, 0);
        QCOMPARE(equalised.detect(colour).cascades[0].rawHits, test::sorted(expected));
    }

    void sizeLimitsAreHonoured()
    {
        SearchOptions search;
        search.tracking = false;
        search.scaleFactor = 1.1;
        search.minSize = cv::Size(60, 60);
        search.maxSize = cv::Size(90, 90);
        Detector detector(bankOf({QStringLiteral("haarcascade_frontalface_alt2.xml")}), search);
        const FrameDetection r = detector.detect(test::readImage(QStringLiteral("messi5.jpg")));
        QVERIFY(!r.cascades[0].rawHits.empty());
        for (const cv::Rect& hit : r.cascades[0].rawHits) {
            QVERIFY(hit.width >= 60 && hit.width <= 90);
        }
    }

    void redecideUsesTheCachedHits()
    {
        SearchOptions search;
        search.tracking = false;
        search.scaleFactor = 1.1;
        Detector detector(bankOf({QStringLiteral("haarcascade_frontalface_alt2.xml")}), search);
        const FrameDetection r = detector.detect(test::readImage(QStringLiteral("messi5.jpg")));
        QVERIFY(r.decision.hit);
        const int n = r.cascades[0].neighbours;
        detector.setDecisionOptions({n, 50.0, 10});
        QVERIFY(!detector.redecide(r).hit);
        detector.setDecisionOptions({n - 1, 50.0, 10});
        QVERIFY(detector.redecide(r).hit);
    }
};

QTEST_APPLESS_MAIN(TestDetector)
#include "testdetector.moc"
