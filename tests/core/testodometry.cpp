#include <cmath>
#include <limits>

#include <QTest>

#include "robot/odometry.h"

using namespace tandem;

namespace {

wifibot::Reply ticks(std::int32_t left, std::int32_t right)
{
    wifibot::Reply r;
    r.leftOdometry = left;
    r.rightOdometry = right;
    return r;
}

} // namespace

class TestOdometry : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void speedsFromTicks()
    {
        // 5312 ticks per metre: 531.2 ticks in 0.5 s is 20 cm/s.
        OdometryTracker t;
        QVERIFY(!t.add(ticks(1000, 1000), 0.0));
        const auto m = t.add(ticks(1531, 1000 - 266), 0.5);
        QVERIFY(m);
        QVERIFY(std::fabs(m->leftCmS - 531 * 100.0 / 5312 / 0.5) < 1e-9);
        QVERIFY(std::fabs(m->rightCmS + 266 * 100.0 / 5312 / 0.5) < 1e-9);
        QCOMPARE(m->intervalS, 0.5);
        QVERIFY(std::fabs(m->mean() - 0.5 * (m->leftCmS + m->rightCmS)) < 1e-12);
        QVERIFY(std::fabs(m->difference() - (m->rightCmS - m->leftCmS)) < 1e-12);
        // No time passed: nothing to say, and the reference stays.
        QVERIFY(!t.add(ticks(9999, 9999), 0.5));
        QVERIFY(std::fabs(t.add(ticks(1531 + 531, 734), 1.0)->leftCmS - 20.0) < 0.01);
    }

    void countersWrap()
    {
        OdometryTracker t(1000.0);
        const std::int32_t max = std::numeric_limits<std::int32_t>::max();
        t.add(ticks(max - 4, std::numeric_limits<std::int32_t>::min() + 4), 0.0);
        const auto m = t.add(ticks(std::numeric_limits<std::int32_t>::min() + 5, max - 5), 0.1);
        QVERIFY(m);
        // +10 ticks and -10 ticks across the wrap, at 1000 ticks per metre in 0.1 s: +-10 cm/s.
        QVERIFY(std::fabs(m->leftCmS - 10.0) < 1e-9);
        QVERIFY(std::fabs(m->rightCmS + 10.0) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TestOdometry)
#include "testodometry.moc"
