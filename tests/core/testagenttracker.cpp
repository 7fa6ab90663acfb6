#include <cmath>

#include <opencv2/core.hpp>

#include <QTest>

#include "control/agenttracker.h"
#include "testsupport.h"

using namespace tandem;

namespace {

constexpr double kDistanceCm = 160.0;

/** The tracker with the simulated world's calibration (the shipped profile). */
AgentTrackerOptions shippedOptions()
{
    QString error;
    const auto world = test::simulatedWorld(0, &error);
    if (!world) {
        qFatal("%s", qPrintable(error));
    }
    AgentTrackerOptions o;
    o.calibration = world->follow.calibration;
    return o;
}

/** A detection of a robot kDistanceCm ahead, straight ahead, @p share of its width wide
 *  (less than 1: a window on part of it, at the whole robot's row). */
AgentDetection robotAhead(const DistanceCalibration& c, double share = 1.0)
{
    const double width = c.profile.widthPx(kDistanceCm) * share;
    const double height = width * 22.0 / 50.0;
    const double row = c.row.rowPx(kDistanceCm);
    AgentDetection d;
    d.location = cv::Rect(int(std::lround(320 - width / 2)), int(std::lround(row - height / 2)),
        int(std::lround(width)), int(std::lround(height)));
    d.selected = 0;
    d.neighbours = 20;
    return d;
}

} // namespace

class TestAgentTracker : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void aWindowOnPartOfTheRobotKeepsItsSize()
    {
        const AgentTrackerOptions o = shippedOptions();
        QVERIFY(o.calibration.row.valid());
        AgentTracker tracker(o);
        const cv::Mat image(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
        const double robotWidth = o.calibration.profile.widthPx(kDistanceCm);
        for (int k = 0; k < 15; ++k) {
            tracker.update(image, {robotAhead(o.calibration)});
        }
        QCOMPARE(int(tracker.agents().size()), 1);
        const int id = tracker.agents().front().id;
        QVERIFY(id >= 0);
        // A cascade's window on two thirds of it (its width ranges far, its row near: they
        // disagree), then nothing (another robot hides it).
        for (int k = 0; k < 8; ++k) {
            tracker.update(image, {robotAhead(o.calibration, 0.67)});
            QCOMPARE(tracker.agents().front().id, id);
        }
        const TrackedAgent& narrow = tracker.agents().front();
        QVERIFY2(std::fabs(narrow.distanceCm - kDistanceCm) < 8.0,
            qPrintable(QString::number(narrow.distanceCm)));
        tracker.update(image, {});
        const TrackedAgent& hidden = tracker.agents().front();
        QVERIFY(!hidden.seen);
        // Its predicted window is the robot's at the filters' distance, not the last window's.
        QVERIFY2(std::fabs(hidden.predictedBox.width - robotWidth) < 0.1 * robotWidth,
            qPrintable(
                QStringLiteral("%1 against %2").arg(hidden.predictedBox.width).arg(robotWidth)));
        // The whole robot seen again is claimed by that prediction: the same identity.
        tracker.update(image, {robotAhead(o.calibration)});
        QCOMPARE(tracker.agents().front().id, id);
        QVERIFY(tracker.agents().front().seen);
    }

    void theSpreadGrowsWhileUnseen()
    {
        const AgentTrackerOptions o = shippedOptions();
        AgentTracker tracker(o);
        const cv::Mat image(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
        for (int k = 0; k < 15; ++k) {
            tracker.update(image, {robotAhead(o.calibration)});
        }
        const TrackedAgent seen = tracker.agents().front();
        QVERIFY(seen.distanceSdCm > 0);
        QVERIFY(seen.offsetSdCm > 0);
        double distanceSd = seen.distanceSdCm;
        double offsetSd = seen.offsetSdCm;
        for (int k = 0; k < 20; ++k) {
            tracker.update(image, {});
            const TrackedAgent& a = tracker.agents().front();
            QVERIFY(a.distanceSdCm > distanceSd);
            QVERIFY(a.offsetSdCm > offsetSd);
            distanceSd = a.distanceSdCm;
            offsetSd = a.offsetSdCm;
        }
        QVERIFY2(distanceSd > 3 * seen.distanceSdCm, qPrintable(QString::number(distanceSd)));
    }
};

QTEST_GUILESS_MAIN(TestAgentTracker)
#include "testagenttracker.moc"
