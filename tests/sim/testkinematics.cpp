#include <cmath>
#include <numbers>

#include <QTest>

#include "sim/kinematics.h"

using namespace tandem;

class TestKinematics : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void straightLineAndEncoders()
    {
        DiffDrive robot;
        for (int i = 0; i < 20; ++i) {
            robot.step(0.5, 0.5, 0.05); // 1 s at 0.5 m/s
        }
        QVERIFY(std::fabs(robot.pose().x - 0.5) < 1e-9);
        QVERIFY(std::fabs(robot.pose().y) < 1e-12);
        // 0.5 m at 5312 ticks per metre
        QCOMPARE(robot.leftTicks(), 2656);
        QCOMPARE(robot.rightTicks(), 2656);
    }

    void turningInPlaceKeepsPosition()
    {
        DiffDrive robot;
        // v_R - v_L = 0.3 m/s over a 0.3 m track: 1 rad/s.
        for (int i = 0; i < 10; ++i) {
            robot.step(-0.15, 0.15, 0.05);
        }
        QVERIFY(std::fabs(robot.pose().theta - 0.5) < 1e-9);
        QVERIFY(std::hypot(robot.pose().x, robot.pose().y) < 1e-12);
        QCOMPARE(robot.leftTicks(), -398);
        QCOMPARE(robot.rightTicks(), 398);
    }

    void circleComesBack()
    {
        const LeaderTrajectory circle(TrajectoryKind::Circle);
        DiffDrive robot;
        const auto [l, r] = LeaderTrajectory::wheelSpeeds(circle.at(0), robot.model().trackM);
        const double period = 2.0 * std::numbers::pi * 0.5 / 0.2;
        const int steps = 1000;
        for (int i = 0; i < steps; ++i) {
            robot.step(l, r, period / steps);
        }
        QVERIFY(std::hypot(robot.pose().x, robot.pose().y) < 1e-6);
        // Halfway round it is one diameter (1 m) to the left.
        DiffDrive half;
        for (int i = 0; i < steps / 2; ++i) {
            half.step(l, r, period / steps);
        }
        QVERIFY(std::fabs(half.pose().y - 1.0) < 1e-6);
    }

    void speedLimit()
    {
        DiffDrive robot;
        robot.step(5.0, -5.0, 0.05);
        const double limit = robot.model().speedOfTicks(360); // 360 ticks per 50 ms
        QVERIFY(std::fabs(limit - 360.0 / 5312.0 / 0.05) < 1e-12);
        QCOMPARE(robot.leftSpeedMps(), limit);
        QCOMPARE(robot.rightSpeedMps(), -limit);
    }

    void encoderNoiseIsSeeded()
    {
        DiffDrive a;
        DiffDrive b;
        DiffDrive c;
        a.setEncoderNoise(2.0, 5);
        b.setEncoderNoise(2.0, 5);
        c.setEncoderNoise(2.0, 6);
        for (int i = 0; i < 100; ++i) {
            a.step(0.2, 0.2, 0.05);
            b.step(0.2, 0.2, 0.05);
            c.step(0.2, 0.2, 0.05);
        }
        QCOMPARE(a.leftTicks(), b.leftTicks());
        QVERIFY(a.leftTicks() != c.leftTicks() || a.rightTicks() != c.rightTicks());
        // 1 m is 5312 ticks; the noise adds sqrt(100) * 2 = 20 ticks of spread.
        QVERIFY(std::abs(a.leftTicks() - 5312) < 100);
    }

    void trajectories()
    {
        TrajectoryKind kind;
        QVERIFY(trajectoryFromName(QStringLiteral("figure8"), &kind));
        QCOMPARE(kind, TrajectoryKind::Figure8);
        QVERIFY(!trajectoryFromName(QStringLiteral("spiral"), &kind));
        QCOMPARE(trajectoryName(TrajectoryKind::StopGo), QStringLiteral("stopgo"));

        const LeaderTrajectory eight(TrajectoryKind::Figure8);
        QVERIFY(eight.at(1.0).turnRadPerS > 0);
        QVERIFY(eight.at(20.0).turnRadPerS < 0); // the second loop, after 2*pi*0.6/0.2 = 18.8 s
        const LeaderTrajectory stopgo(TrajectoryKind::StopGo);
        QCOMPARE(stopgo.at(1.0).speedMps, 0.25);
        QCOMPARE(stopgo.at(5.0).speedMps, 0.0);

        const LeaderTrajectory r1(TrajectoryKind::Random, 3);
        const LeaderTrajectory r2(TrajectoryKind::Random, 3);
        const LeaderTrajectory r3(TrajectoryKind::Random, 4);
        bool differs = false;
        for (double t = 0; t < 30; t += 0.7) {
            QCOMPARE(r1.at(t).speedMps, r2.at(t).speedMps);
            QVERIFY(r1.at(t).speedMps >= 0 && r1.at(t).speedMps <= 0.3);
            differs = differs || r1.at(t).turnRadPerS != r3.at(t).turnRadPerS;
        }
        QVERIFY(differs);
    }
};

QTEST_APPLESS_MAIN(TestKinematics)
#include "testkinematics.moc"
