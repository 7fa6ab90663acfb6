#include <cmath>

#include <QSignalSpy>
#include <QTest>

#include "sim/simrobotlink.h"
#include "sim/simulatedsource.h"

using namespace tandem;

Q_DECLARE_METATYPE(tandem::wifibot::Reply)

namespace {

SimSession::Options options(TrajectoryKind trajectory, bool leaderMoves)
{
    SimSession::Options o;
    o.robots.trajectory = trajectory;
    o.robots.leaderMoves = leaderMoves;
    o.robots.encoderNoiseTicks = 0;
    o.seed = 8;
    return o;
}

} // namespace

class TestInProcess : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void linkDrivesTheFollower()
    {
        SimSession session(options(TrajectoryKind::Line, false));
        SimRobotLink link(session);
        QSignalSpy states(&link, &RobotLink::stateChanged);
        QSignalSpy replies(&link, &RobotLink::replyReceived);
        link.open();
        QCOMPARE(link.state(), RobotLink::State::Connected);
        QCOMPARE(states.count(), 1);

        link.setSpeeds(100, 100);
        for (int i = 0; i < 20; ++i) {
            link.controlStep();
            session.advance(50);
        }
        QCOMPARE(replies.count(), 20);
        const auto last = replies.last().at(0).value<wifibot::Reply>();
        // 100 ticks per 50 ms for 19 periods by the time of the last reply.
        QCOMPARE(last.leftOdometry, 1900);
        QCOMPARE(int(last.leftSpeed), 100);
        QVERIFY(std::fabs(session.robots().followerPose().x - 2000.0 / 5312.0) < 1e-6);

        // The link goes quiet: the firmware's watchdog stops the robot.
        session.advance(200);
        QVERIFY(session.robots().stoppedByWatchdog());
        link.setSpeeds(400, -400); // clipped to the firmware's 360
        link.controlStep();
        // A reply reports the wheels as they turned since the last one: the next tells.
        session.advance(50);
        link.controlStep();
        QCOMPARE(int(replies.last().at(0).value<wifibot::Reply>().rightSpeed), -360);
        link.close(); // sends a stop frame first
        session.advance(20);
        QVERIFY(!session.robots().stoppedByWatchdog());
        QCOMPARE(int(session.robots().reply().leftSpeed), 0);
        QCOMPARE(link.state(), RobotLink::State::Disconnected);
    }

    void cameraSeesThePastByItsDelay()
    {
        // The leader drives straight away at 0.2 m/s from a still follower.
        SimSession session(options(TrajectoryKind::Line, true));
        SimulatedSource camera(session);
        Frame frame;
        for (int i = 0; i < 20; ++i) {
            QVERIFY(camera.read(frame));
        }
        QCOMPARE(frame.index, 19);
        QCOMPARE(frame.image.size(), cv::Size(640, 480));
        QCOMPARE(session.nowMs(), std::int64_t(19 * 67));
        QCOMPARE(camera.lastCaptureMs(), session.nowMs() - 250);
        const SimFrame& seen = camera.lastFrame();
        QVERIFY(seen.truth.visible);
        const PinholeCamera cam;
        const LeaderGeometry now
            = leaderGeometry(cam, session.robots().followerPose(), session.robots().leaderPose());
        // The frame shows the leader 250 ms ago: 5 cm nearer than it is now.
        QVERIFY2(std::fabs((now.distanceCm - seen.geometry.distanceCm) - 5.0) < 0.3,
            qPrintable(
                QStringLiteral("%1 vs %2").arg(now.distanceCm).arg(seen.geometry.distanceCm)));
        const auto [f, l] = session.posesAt(camera.lastCaptureMs());
        QCOMPARE(seen.geometry.distanceCm, leaderGeometry(cam, f, l).distanceCm);
    }
};

QTEST_APPLESS_MAIN(TestInProcess)
#include "testinprocess.moc"
