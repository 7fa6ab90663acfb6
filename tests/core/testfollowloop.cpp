#include <cmath>
#include <limits>
#include <vector>

#include <QTest>

#include "control/followloop.h"
#include "detection/viewclass.h"

using namespace tandem;

namespace {

/** What a detection of a leader @p distanceCm away, @p offsetCm to the right, measures. */
FollowMeasurement seen(const FollowOptions& options, double distanceCm, double offsetCm)
{
    const double w = options.calibration.profile.widthPx(distanceCm);
    return {w, offsetCm * w / options.calibration.robotWidthCm, ViewClass::Unknown, {}, {}};
}

/** The recorded motion: the leader's true distance and offset at @p tS. */
double trueDistance(double tS)
{
    return 170.0 + 30.0 * std::sin(0.6 * tS);
}
double trueOffset(double tS)
{
    return 25.0 * std::sin(0.4 * tS + 0.5);
}

/**
 * The loop on a camera standing still that sees the recorded motion at @p fps with the
 * camera's 250 ms delay; the EKF distance and offset of every period.
 */
std::vector<std::pair<double, double>> estimatesAt(double fps, double durationS)
{
    FollowOptions o;
    o.driving = false; // a camera without a robot
    FollowLoop loop(o);
    std::vector<std::pair<double, double>> estimates;
    const auto keep = [&](const FollowTick& t) {
        estimates.emplace_back(t.step.ekfDistanceCm, t.step.ekfOffsetCm);
    };
    for (int i = 0;; ++i) {
        const double frameS = i / fps;
        if (frameS >= durationS) {
            break;
        }
        loop.advanceTo(frameS, keep);
        const double capturedS = frameS - 0.25;
        loop.addMeasurement(seen(o, trueDistance(capturedS), trueOffset(capturedS)));
    }
    loop.advanceTo(durationS, keep);
    return estimates;
}

/** The old way of the window's live sources: one controller step per frame, whatever the rate;
 *  the EKF distance at every frame, with its time. */
std::vector<std::pair<double, double>> steppedPerFrame(double fps, double durationS)
{
    FollowOptions o;
    o.driving = false;
    FollowLoop loop(o);
    std::vector<std::pair<double, double>> estimates;
    for (int i = 0; i / fps < durationS; ++i) {
        const double capturedS = i / fps - 0.25;
        loop.addMeasurement(seen(o, trueDistance(capturedS), trueOffset(capturedS)));
        estimates.emplace_back(i / fps, loop.step().step.ekfDistanceCm);
    }
    return estimates;
}

double rmsDifference(const std::vector<std::pair<double, double>>& a,
    const std::vector<std::pair<double, double>>& b, bool distance, size_t from)
{
    double sum = 0;
    size_t n = 0;
    for (size_t k = from; k < std::min(a.size(), b.size()); ++k) {
        const double d = distance ? a[k].first - b[k].first : a[k].second - b[k].second;
        sum += d * d;
        ++n;
    }
    return std::sqrt(sum / double(n));
}

} // namespace

class TestFollowLoop : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void commandsAreGuarded()
    {
        const WifibotModel model;
        bool guarded = true;
        // 1 m/s is 265.6 ticks per 50 ms.
        wifibot::Command c = FollowLoop::commandOf(100.0, -50.0, model, &guarded);
        QVERIFY(!guarded);
        QCOMPARE(c.left, 266);
        QCOMPARE(c.right, -133);
        // The limit itself passes, past it is a stop, as is anything not finite.
        const double limitCmS = model.speedOfTicks(360) * 100.0;
        c = FollowLoop::commandOf(limitCmS, -limitCmS, model, &guarded);
        QVERIFY(!guarded);
        QCOMPARE(c.left, 360);
        QCOMPARE(c.right, -360);
        for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                 std::numeric_limits<double>::infinity(), -1e300, limitCmS * 1.01}) {
            c = FollowLoop::commandOf(20.0, bad, model, &guarded);
            QVERIFY(guarded);
            QCOMPARE(c.left, 0);
            QCOMPARE(c.right, 0);
        }
    }

    void aNonFiniteStepBecomesAStop()
    {
        FollowOptions o;
        o.path = MeasurementPath::Raw;
        o.distanceGain = std::numeric_limits<double>::quiet_NaN();
        FollowLoop loop(o);
        loop.addMeasurement(seen(o, 220, 0));
        const FollowTick t = loop.step();
        QVERIFY(!std::isfinite(t.step.leftCmS));
        QVERIFY(t.guarded);
        QCOMPARE(t.command.left, 0);
        QCOMPARE(t.command.right, 0);

        // A sane one drives: 60 cm too far, forward at the 60 cm/s limit.
        o.distanceGain = 2.0;
        FollowLoop sane(o);
        sane.addMeasurement(seen(o, 220, 0));
        const FollowTick u = sane.step();
        QVERIFY(!u.guarded);
        QVERIFY(u.command.left > 150 && u.command.left == u.command.right);
    }

    void notDrivingCommandsAStop()
    {
        FollowOptions o;
        o.path = MeasurementPath::Raw;
        o.driving = false;
        FollowLoop loop(o);
        loop.addMeasurement(seen(o, 220, 0));
        const FollowTick t = loop.step();
        QVERIFY(t.step.rawDistanceCm);
        QVERIFY(!t.guarded);
        QCOMPARE(t.command.left, 0);
    }

    void theNewestMeasurementIsUsedOnce()
    {
        FollowOptions o;
        o.path = MeasurementPath::Raw;
        FollowLoop loop(o);
        loop.addMeasurement(seen(o, 200, 0));
        loop.addMeasurement(seen(o, 180, 0));
        FollowTick t = loop.step();
        QVERIFY(t.measurement);
        QVERIFY(std::fabs(*t.step.rawDistanceCm - 180.0) < 0.5);
        t = loop.step();
        QVERIFY(!t.measurement);
        QVERIFY(!t.step.rawDistanceCm);
        QCOMPARE(t.period, 1);
        QCOMPARE(t.tS, 0.05);
    }

    void advanceToStepsThePeriodsDue()
    {
        FollowLoop loop;
        int ticks = 0;
        const auto count = [&](const FollowTick&) { ++ticks; };
        QCOMPARE(loop.advanceTo(0.0, count), 0);
        QCOMPARE(loop.advanceTo(0.01, count), 1); // the period at 0
        QCOMPARE(loop.advanceTo(0.05, count), 0); // the one at 0.05 is not before 0.05
        QCOMPARE(loop.advanceTo(0.1001, count), 2);
        QCOMPARE(ticks, 3);
        QCOMPARE(loop.periods(), 3);
        QCOMPARE(loop.nextStepS(), 0.15);
    }

    void odometryIsTimedByMeasurementNotArrival()
    {
        // The follower drives at 40 cm/s; its replies arrive with 0-40 ms of jitter, each
        // stamped with the time its state was measured.
        FollowOptions o;
        o.driving = false;
        FollowLoop loop(o);
        const double ticksPerS = 0.40 * loop.model().ticksPerMetre;
        std::vector<double> seenSpeeds;
        for (int k = 0; k < 40; ++k) {
            wifibot::Reply r;
            r.leftOdometry = std::int32_t(std::lround(k * 0.05 * ticksPerS));
            r.rightOdometry = r.leftOdometry;
            const double measuredS = k * 0.05;
            const double arrivalS = measuredS + 0.040 * ((k * 7) % 5) / 4.0;
            loop.advanceTo(arrivalS, {});
            loop.addReply(r, measuredS);
            const FollowTick t = loop.step();
            if (t.wheels) {
                seenSpeeds.push_back(t.wheels->mean());
            }
        }
        QVERIFY(seenSpeeds.size() > 30);
        for (const double v : seenSpeeds) {
            QVERIFY2(std::fabs(v - 40.0) < 0.3, qPrintable(QString::number(v)));
        }
    }

    void estimatesDoNotDependOnTheFrameRate()
    {
        const double durationS = 30.0;
        const auto at5 = estimatesAt(5, durationS);
        const auto at15 = estimatesAt(15, durationS);
        const auto at30 = estimatesAt(30, durationS);
        // One period every 50 ms whatever the rate.
        QCOMPARE(at5.size(), size_t(600));
        QCOMPARE(at15.size(), at5.size());
        QCOMPARE(at30.size(), at5.size());
        // Against the truth the filter tracks (its R of 200 px² smooths a leader moving at up
        // to 18 cm/s by a few cm); against each other the rates differ by what a frame every
        // 200, 67 or 33 ms sees of it.
        const size_t from = 100; // after 5 s
        double truthError30 = 0;
        for (size_t k = from; k < at30.size(); ++k) {
            const double e = at30[k].first - trueDistance(k * 0.05);
            truthError30 += e * e;
        }
        truthError30 = std::sqrt(truthError30 / double(at30.size() - from));
        qInfo("EKF distance error against the truth at 30 fps: %.2f cm RMS", truthError30);
        QVERIFY2(truthError30 < 6.0, qPrintable(QString::number(truthError30)));
        const double d15 = rmsDifference(at15, at30, true, from);
        const double d5 = rmsDifference(at5, at30, true, from);
        const double x15 = rmsDifference(at15, at30, false, from);
        const double x5 = rmsDifference(at5, at30, false, from);
        qInfo("RMS difference to 30 fps: 15 fps %.2f / %.2f cm, 5 fps %.2f / %.2f cm", d15, x15, d5,
            x5);
        QVERIFY2(d15 < 1.0 && x15 < 1.0,
            qPrintable(QStringLiteral("15 vs 30 fps: %1 %2 cm").arg(d15).arg(x15)));
        QVERIFY2(d5 < 4.0 && x5 < 4.0,
            qPrintable(QStringLiteral("5 vs 30 fps: %1 %2 cm").arg(d5).arg(x5)));

        // Stepped once per frame instead, the filters' 50 ms period and 5-period delay are
        // wrong by the frame rate: at 5 fps the estimates are far from the 30 fps loop's.
        double old5 = 0;
        int n = 0;
        for (const auto& [tS, distanceCm] : steppedPerFrame(5, durationS)) {
            const auto k = size_t(std::lround(tS / 0.05));
            if (k >= from && k < at30.size()) {
                old5 += std::pow(distanceCm - at30[k].first, 2);
                ++n;
            }
        }
        old5 = std::sqrt(old5 / n);
        qInfo("stepped once per frame at 5 fps: %.2f cm from the 30 fps loop", old5);
        QVERIFY2(old5 > 3 * d5, qPrintable(QString::number(old5)));
    }
};

QTEST_APPLESS_MAIN(TestFollowLoop)
#include "testfollowloop.moc"
