#include <opencv2/imgproc.hpp>

#include <QTest>

#include "detection/detector.h"
#include "testsupport.h"

using namespace tandem;

namespace {

/** Messi's face with some context, cut from messi5.jpg. */
const cv::Rect kFaceCrop{205, 25, 160, 160};

/** A 640x480 frame of smooth noise with the face crop pasted at @p at. */
cv::Mat frameWithFaceAt(const cv::Point& at)
{
    cv::Mat frame(480, 640, CV_8UC3);
    cv::RNG rng(7);
    rng.fill(frame, cv::RNG::UNIFORM, 60, 190);
    cv::GaussianBlur(frame, frame, cv::Size(0, 0), 6.0);
    const cv::Mat face = test::readImage(QStringLiteral("messi5.jpg"))(kFaceCrop);
    face.copyTo(frame(cv::Rect(at, kFaceCrop.size())));
    return frame;
}

Detector faceDetector(SearchOptions search = {})
{
    CascadeBank bank;
    bank.load(test::stockCascade(QStringLiteral("haarcascade_frontalface_alt2.xml")));
    return Detector(std::move(bank), search, DecisionOptions{3, 50.0, 10});
}

bool inside(const cv::Rect& inner, const cv::Rect& outer)
{
    return (inner & outer) == inner;
}

} // namespace

class TestTracking : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void trackingFindsWhatFullSearchFinds()
    {
        const cv::Mat still = test::readImage(QStringLiteral("messi5.jpg"));
        SearchOptions fullOnly;
        fullOnly.tracking = false;
        Detector full = faceDetector(fullOnly);
        const FrameDetection reference = full.detect(still);
        QVERIFY(reference.decision.hit);
        const cv::Rect expected = *reference.decision.location;

        Detector tracker = faceDetector();
        const FrameDetection first = tracker.detect(still);
        QCOMPARE(first.mode, SearchMode::Full);
        QCOMPARE(*first.decision.location, expected);
        for (int i = 1; i < 6; ++i) {
            const FrameDetection r = tracker.detect(still);
            QCOMPARE(r.mode, SearchMode::Tracking);
            QVERIFY(r.searchRegion.area() < still.cols * still.rows / 4);
            QVERIFY(inside(expected, r.searchRegion));
            QVERIFY(r.minSize.width >= int(0.8 * expected.width) - 1);
            QVERIFY(r.maxSize.width <= int(1.2 * expected.width) + 1);
            for (const cv::Rect& hit : r.cascades[0].rawHits) {
                QVERIFY(inside(hit, r.searchRegion));
                QVERIFY(hit.width >= r.minSize.width && hit.width <= r.maxSize.width);
            }
            QVERIFY(r.decision.hit);
            QVERIFY2(test::maxCornerDistance(*r.decision.location, expected) <= 4,
                qPrintable(QStringLiteral("frame %1: tracked %2,%3 %4x%5, full %6,%7 %8x%9")
                               .arg(i)
                               .arg(r.decision.location->x)
                               .arg(r.decision.location->y)
                               .arg(r.decision.location->width)
                               .arg(r.decision.location->height)
                               .arg(expected.x)
                               .arg(expected.y)
                               .arg(expected.width)
                               .arg(expected.height)));
        }
    }

    void reacquiresAfterAJump()
    {
        const cv::Point a(40, 40);
        const cv::Point b(440, 290);
        SearchOptions search;
        search.framesToReacquire = 2;
        Detector tracker = faceDetector(search);

        for (int i = 0; i < 3; ++i) {
            const FrameDetection r = tracker.detect(frameWithFaceAt(a));
            QVERIFY2(r.decision.hit, qPrintable(QStringLiteral("frame %1 at A").arg(i)));
            QVERIFY(inside(*r.decision.location, cv::Rect(a, kFaceCrop.size())));
            QCOMPARE(r.mode, i == 0 ? SearchMode::Full : SearchMode::Tracking);
        }
        // The face jumps to B: tracking looks around A and finds nothing...
        const cv::Mat atB = frameWithFaceAt(b);
        std::vector<FrameDetection> after;
        for (int i = 0; i < 8; ++i) {
            after.push_back(tracker.detect(atB));
        }
        QCOMPARE(after[0].mode, SearchMode::Tracking);
        QVERIFY(!after[0].decision.hit);
        QCOMPARE(after[1].mode, SearchMode::Tracking);
        // ...so after framesToReacquire frames the full search resumes and finds it at B.
        QCOMPARE(after[2].mode, SearchMode::Full);
        QCOMPARE(after[2].searchRegion, cv::Rect(0, 0, 640, 480));
        int firstHitAtB = -1;
        for (int i = 2; i < int(after.size()); ++i) {
            if (after[size_t(i)].decision.hit) {
                firstHitAtB = i;
                break;
            }
        }
        QVERIFY2(firstHitAtB > 0, "never re-acquired");
        const FrameDetection& hit = after[size_t(firstHitAtB)];
        QVERIFY(inside(*hit.decision.location, cv::Rect(b, kFaceCrop.size())));
        // Once re-acquired it tracks again, around B.
        const FrameDetection& next = after.back();
        QCOMPARE(next.mode, SearchMode::Tracking);
        QVERIFY(next.decision.hit);
        QVERIFY(inside(*next.decision.location, cv::Rect(b, kFaceCrop.size())));
    }

    void userSizeLimitsHoldWhileTracking()
    {
        SearchOptions search;
        search.maxSize = cv::Size(42, 42);
        Detector tracker = faceDetector(search);
        const cv::Mat still = test::readImage(QStringLiteral("messi5.jpg"));
        const FrameDetection first = tracker.detect(still);
        QVERIFY(first.decision.hit);
        QVERIFY(first.decision.location->width <= 42);
        const FrameDetection next = tracker.detect(still);
        QCOMPARE(next.mode, SearchMode::Tracking);
        QVERIFY(next.maxSize.width <= 42);
        for (const cv::Rect& hit : next.cascades[0].rawHits) {
            QVERIFY(hit.width <= 42);
        }
    }

    void noTrackingStaysInFullSearch()
    {
        SearchOptions search;
        search.tracking = false;
        search.scaleFactor = 1.1;
        Detector detector = faceDetector(search);
        const cv::Mat still = test::readImage(QStringLiteral("messi5.jpg"));
        for (int i = 0; i < 3; ++i) {
            const FrameDetection r = detector.detect(still);
            QVERIFY(r.decision.hit);
            QCOMPARE(r.mode, SearchMode::Full);
        }
    }
};

QTEST_APPLESS_MAIN(TestTracking)
#include "testtracking.moc"
