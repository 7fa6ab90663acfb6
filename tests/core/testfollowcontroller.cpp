#include <cmath>

#include <QTest>

#include "control/followcontroller.h"
#include "detection/decision.h"

using namespace tandem;

namespace {

/** A detection of a leader @p distanceCm away, @p offsetCm to the right, by @p options' model. */
FollowMeasurement seen(const FollowOptions& options, double distanceCm, double offsetCm)
{
    const double w = options.calibration.profile.widthPx(distanceCm);
    return {w, offsetCm * w / options.calibration.robotWidthCm, ViewClass::Unknown, {}, {}};
}

/** Options whose calibration also ranges by the row: d(y) = 8000 / (y - 200) cm. */
FollowOptions withRow(MeasurementPath path)
{
    FollowOptions o;
    o.path = path;
    o.calibration.row = RowProfile{8000, 200, 0};
    return o;
}

/** A window as wide as a leader @p widthCm away, its centre on the row of @p rowCm. */
FollowMeasurement seenAt(const FollowOptions& options, double widthCm, double rowCm)
{
    return {options.calibration.profile.widthPx(widthCm), 0, ViewClass::Unknown,
        options.calibration.row.rowPx(rowCm), {}};
}

/** A controller of @p options that has seen the leader 170 and 168 cm away (rows 160, 159). */
FollowController warmedUp(const FollowOptions& options)
{
    FollowController f(options);
    f.step(10, 10, seenAt(options, 170, 160));
    f.step(10, 10, seenAt(options, 168, 159));
    return f;
}

} // namespace

class TestFollowController : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void pathNames()
    {
        MeasurementPath p = MeasurementPath::Raw;
        QVERIFY(measurementPathFromName(QStringLiteral("median"), &p));
        QCOMPARE(p, MeasurementPath::Median);
        QVERIFY(!measurementPathFromName(QStringLiteral("kalman"), &p));
        QCOMPARE(measurementPathNames(),
            QStringList({QStringLiteral("raw"), QStringLiteral("median"), QStringLiteral("ekf")}));
    }

    void proportionalOnDistanceAndBearing()
    {
        FollowOptions o;
        o.path = MeasurementPath::Raw;
        FollowController c(o);
        // At the set point, straight ahead: stand still.
        FollowStep s = c.step(0, 0, seen(o, 160, 0));
        QVERIFY(s.tracking);
        QVERIFY(std::fabs(s.leftCmS) < 1e-6 && std::fabs(s.rightCmS) < 1e-6);
        // 20 cm too far: forward at gain x error on both wheels.
        s = c.step(0, 0, seen(o, 180, 0));
        QVERIFY(std::fabs(s.distanceErrorCm - 20) < 1e-6);
        QVERIFY(std::fabs(s.leftCmS - o.distanceGain * 20) < 1e-6);
        QVERIFY(std::fabs(s.rightCmS - s.leftCmS) < 1e-9);
        // Too near: backwards.
        s = c.step(0, 0, seen(o, 140, 0));
        QVERIFY(s.leftCmS < 0 && s.rightCmS < 0);
        // A leader to the right: turn right, the left wheel faster, by track x gain x bearing.
        s = c.step(0, 0, seen(o, 160, 16));
        const double turn = o.trackCm * o.bearingGain * 16 / 160;
        QVERIFY(std::fabs((s.leftCmS - s.rightCmS) - turn) < 1e-6);
        QVERIFY(std::fabs(s.leftCmS + s.rightCmS) < 1e-6);
        // Saturation.
        s = c.step(0, 0, seen(o, 440, 300));
        QVERIFY(0.5 * (s.leftCmS + s.rightCmS) <= o.maxForwardCmS + 1e-9);
        QVERIFY(s.leftCmS - s.rightCmS <= o.maxTurnCmS + 1e-9);
    }

    void holdsThenStopsWhenTheLeaderIsLost()
    {
        FollowOptions o;
        o.path = MeasurementPath::Raw;
        o.lostAfterPeriods = 4;
        FollowController c(o);
        FollowStep s = c.step(0, 0, std::nullopt);
        QVERIFY(!s.tracking); // nothing seen yet: stand
        QCOMPARE(s.leftCmS, 0.0);
        c.step(0, 0, seen(o, 200, 0));
        for (int i = 0; i < 3; ++i) {
            s = c.step(0, 0, std::nullopt);
            QVERIFY(s.tracking);
            QVERIFY(!s.rawDistanceCm);
            QVERIFY(s.leftCmS > 0); // the last measurement held
        }
        s = c.step(0, 0, std::nullopt);
        QVERIFY(!s.tracking);
        QCOMPARE(s.leftCmS, 0.0);
        QCOMPARE(s.rightCmS, 0.0);
    }

    void medianPathIgnoresAnOutlier()
    {
        FollowOptions o;
        o.path = MeasurementPath::Median;
        FollowController c(o);
        for (int i = 0; i < 5; ++i) {
            c.step(0, 0, seen(o, 200, 0));
        }
        const FollowStep s = c.step(0, 0, seen(o, 400, 0));
        QVERIFY(std::fabs(*s.rawDistanceCm - 400) < 1e-6);
        QVERIFY(std::fabs(s.medianDistanceCm - 200) < 1e-6);
        QVERIFY(std::fabs(s.distanceErrorCm - 40) < 1e-6);
    }

    void viewGroupProfiles()
    {
        // A side view's window narrower at the same distance: with a side profile the
        // controller reads it at the every-view scale.
        FollowOptions o;
        o.path = MeasurementPath::Raw;
        DistanceProfile side = o.calibration.profile;
        side.b1 *= 1.1;
        side.b2 *= 1.1;
        o.calibration.side = side;
        FollowController c(o);
        const double w = side.widthPx(200);
        FollowStep s = c.step(0, 0, FollowMeasurement{w, 0, ViewClass::SideExtreme, {}, {}});
        QVERIFY(std::fabs(*s.rawDistanceCm - 200) < 1e-6);
        // Without a profile of its group (front/back here) the width is taken as it is.
        s = c.step(0, 0, FollowMeasurement{w, 0, ViewClass::FrontBack, {}, {}});
        QVERIFY(std::fabs(*s.rawDistanceCm - o.calibration.profile.distanceCm(w)) < 1e-6);
        QVERIFY(*s.rawDistanceCm > 205); // narrower: farther on the every-view scale
    }

    void rawAndMedianPathsRangeByTheRow()
    {
        // Width 190 cm, row 8000 / (250 - 200) = 160 cm: 1.19 apart, a whole-robot window.
        FollowOptions o = withRow(MeasurementPath::Raw);
        QCOMPARE(o.calibration.row.rowPx(160), 250.0);
        FollowController raw(o);
        FollowStep s = raw.step(0, 0, seenAt(o, 190, 160));
        QVERIFY(!s.inconsistent);
        QVERIFY(std::fabs(*s.rawDistanceCm - 190) < 1e-6); // still the paper's d(w)
        QVERIFY(std::fabs(*s.rowDistanceCm - 160) < 1e-9);
        QVERIFY(std::fabs(s.distanceErrorCm) < 1e-9); // the controller acts on the row
        // --no-row: the width, 30 cm too far.
        o.useRow = false;
        FollowController widthOnly(o);
        s = widthOnly.step(0, 0, seenAt(o, 190, 160));
        QVERIFY(std::fabs(s.distanceErrorCm - 30) < 1e-6);

        FollowOptions m = withRow(MeasurementPath::Median);
        FollowController median(m);
        for (const double row : {180.0, 170.0, 200.0}) {
            s = median.step(0, 0, seenAt(m, 190, row));
        }
        // The medians 180, 175, 180: each within MaxChange's 15 cm of the one before.
        QVERIFY(std::fabs(s.medianDistanceCm - 180) < 1e-9);
        QVERIFY(std::fabs(s.distanceErrorCm - 20) < 1e-9);
    }

    void partialWindowsRangeForNoPath()
    {
        FollowOptions o = withRow(MeasurementPath::Raw);
        FollowController c(o);
        c.step(0, 0, seenAt(o, 170, 160));
        // Too narrow for its row (the front face of a diagonal view): 240 / 160 = 1.5.
        FollowMeasurement partial = seenAt(o, 240, 160);
        partial.offsetPx = 8;
        FollowStep s = c.step(0, 0, partial);
        QVERIFY(s.inconsistent);
        QVERIFY(std::fabs(*s.rawDistanceCm - 240) < 1e-6); // reported all the same
        QVERIFY(s.rowDistanceCm && s.rawOffsetCm);
        QVERIFY(s.tracking);
        QVERIFY(std::fabs(s.distanceErrorCm) < 1e-9); // the 160 cm before it held
        // The raw path drops it whole: the offset 0 before it held too.
        QVERIFY(std::fabs(s.offsetErrorCm) < 1e-9);
        // Too wide (120 / 160 = 0.75) is as wrong.
        s = c.step(0, 0, seenAt(o, 120, 160));
        QVERIFY(s.inconsistent);
        QVERIFY(std::fabs(s.distanceErrorCm) < 1e-9);
        // Within the ratio (1.2) it is used.
        s = c.step(0, 0, seenAt(o, 192, 160));
        QVERIFY(!s.inconsistent);
        // Ratio 0 keeps everything; the row still ranges.
        o.maxRangeRatio = 0;
        FollowController all(o);
        s = all.step(0, 0, seenAt(o, 240, 170));
        QVERIFY(!s.inconsistent);
        QVERIFY(std::fabs(s.distanceErrorCm - 10) < 1e-9);

        // The distance EKF does not see such a detection: it only predicts, as without one;
        // the offset EKF does.
        FollowOptions e = withRow(MeasurementPath::Ekf);
        FollowController dropped = warmedUp(e);
        FollowController none = warmedUp(e);
        const FollowStep a = dropped.step(10, 12, partial);
        const FollowStep b = none.step(10, 12, std::nullopt);
        QVERIFY(a.inconsistent);
        QCOMPARE(a.ekfDistanceCm, b.ekfDistanceCm);
        // Pulled towards the 8 px on the right.
        QVERIFY2(a.ekfOffsetCm > b.ekfOffsetCm + 1,
            qPrintable(QStringLiteral("%1 %2").arg(a.ekfOffsetCm).arg(b.ekfOffsetCm)));
    }

    void windowsCutByTheEdgeRangeForNoPath()
    {
        // A window reaching past the frame's edge (Decision::partial) is shown and kept out of
        // ranging as an inconsistent one: the raw path holds the range before it, the distance
        // EKF only predicts, the offset EKF still observes its offset.
        FollowOptions o = withRow(MeasurementPath::Raw);
        FollowController c(o);
        c.step(0, 0, seenAt(o, 170, 160));
        FollowMeasurement cut = seenAt(o, 160, 160); // consistent, but cut by the edge
        cut.partial = true;
        cut.offsetPx = 8;
        FollowStep s = c.step(0, 0, cut);
        QVERIFY(s.partial);
        QVERIFY(!s.inconsistent);
        QVERIFY(s.rawDistanceCm && s.rowDistanceCm && s.rawOffsetCm); // shown
        QVERIFY(std::fabs(s.distanceErrorCm) < 1e-9);                 // the 160 cm before it
        QVERIFY(std::fabs(s.offsetErrorCm) < 1e-9);
        cut.partial = false;
        s = c.step(0, 0, cut);
        QVERIFY(!s.partial);
        QVERIFY(s.offsetErrorCm > 0); // the same window inside the frame is used

        FollowOptions e = withRow(MeasurementPath::Ekf);
        FollowController dropped = warmedUp(e);
        FollowController none = warmedUp(e);
        FollowMeasurement far = seenAt(e, 250, 250);
        far.partial = true;
        far.offsetPx = 8;
        const FollowStep a = dropped.step(10, 12, far);
        const FollowStep b = none.step(10, 12, std::nullopt);
        QCOMPARE(a.ekfDistanceCm, b.ekfDistanceCm);
        QVERIFY(a.ekfOffsetCm > b.ekfOffsetCm + 1);

        // measureDecision carries the flag.
        const cv::Mat image(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
        Decision d;
        d.hit = true;
        d.location = cv::Rect(-20, 50, 60, 26);
        d.partial = true;
        QVERIFY(measureDecision(image, d)->partial);
    }

    void measuresADecidedWindow()
    {
        const cv::Mat image(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
        Decision d;
        QVERIFY(!measureDecision(image, d));
        d.hit = true;
        QVERIFY(!measureDecision(image, d)); // a hit needs its window
        d.location = cv::Rect(100, 50, 60, 26);
        d.viewClass = ViewClass::Side;
        const auto m = measureDecision(image, d);
        QVERIFY(m);
        QCOMPARE(m->widthPx, 60.0);
        QCOMPARE(m->offsetPx, 100 + 30 - 160.0); // centre 130 against the image's 160
        QCOMPARE(m->centreRowPx.value_or(0), 63.0);
        QCOMPARE(m->viewClass, ViewClass::Side);
    }

    void headingGivesTheLeadersSidewaysSpeed()
    {
        // A leader 160 cm away showing its left side (yaw 90) drives to the image's left at
        // 20 cm/s while the follower stands; each detection shows the scene 250 ms before.
        // With the heading, the speed along the heading comes out near 20 cm/s (positive:
        // forwards); without it, or from front views, there is none.
        const auto run = [](bool heading, ViewClass viewClass) {
            FollowOptions o;
            o.useHeading = heading;
            o.driving = false;
            FollowController c(o);
            FollowStep s;
            double worst = 0;
            for (int k = 0; k < 120; ++k) {
                const double t = k * 0.05;
                FollowMeasurement m = seen(o, 160, 60 - 20 * (t - 0.25));
                m.viewClass = viewClass;
                m.yawDeg = 90;
                s = c.step(0, 0, m);
                if (t >= 4) {
                    worst = std::max(worst, std::fabs(s.ekfOffsetCm - (60 - 20 * t)));
                }
            }
            return std::pair{s.leaderSpeedCmS, worst};
        };
        const auto [speed, worst] = run(true, ViewClass::SideExtreme);
        QVERIFY2(speed > 15 && speed < 25, qPrintable(QString::number(speed)));
        QVERIFY2(worst < 3, qPrintable(QString::number(worst)));
        QCOMPARE(run(false, ViewClass::SideExtreme).first, 0.0);
        QCOMPARE(run(true, ViewClass::FrontBack).first, 0.0);
    }

    void ekfPathFollowsTheFilter()
    {
        // Measurements of a still leader while the follower drives at it: the EKF (with the
        // wheels' input and the delay) ends near the truth.
        FollowOptions o;
        o.tuning.delaySteps = 0;
        FollowController c(o);
        double truth = 250;
        FollowStep s;
        for (int k = 0; k < 60; ++k) {
            truth -= 20 * 0.05;
            s = c.step(20, 20, seen(o, truth, 0));
        }
        QVERIFY2(
            std::fabs(s.ekfDistanceCm - truth) < 2.0, qPrintable(QString::number(s.ekfDistanceCm)));
        QVERIFY(std::fabs(s.distanceErrorCm - (s.ekfDistanceCm - o.setPointCm)) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TestFollowController)
#include "testfollowcontroller.moc"
