#include <algorithm>
#include <cmath>
#include <set>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "annotation/imglabdataset.h"
#include "sim/followsimulation.h"
#include "sim/simrobots.h"
#include "sim/simworld.h"
#include "testsupport.h"

using namespace tandem;
using namespace tandem::test;

namespace {

/** A run in a seeded world of @p robots, the leader driving straight away (robot 1 crosses
 *  between follower and leader about 11 s in) or on @p trajectory, with every period's frames
 *  kept. */
struct MultiRun
{
    FollowSimulationSummary summary;
    std::vector<FollowSimulationFrame> frames;
};

MultiRun runWorld(int robots, double durationS, int leaderId = -1,
    TrajectoryKind trajectory = TrajectoryKind::Line)
{
    MultiRun run;
    QString error;
    auto o = simulatedWorld(durationS, &error);
    if (!o) {
        qFatal("%s", qPrintable(error));
    }
    o->trajectory = trajectory;
    o->seed = 1;
    o->robots = robots;
    o->leaderId = leaderId;
    // As `tandem-cli follow --sim` turns: an ideal differential drive's c.
    o->follow.offsetRotationGain = 1.0 / o->follow.trackCm;
    const bool ran = runFollowSimulation(
        *o,
        [&](const FollowSimulationRow& row) {
            for (const FollowSimulationFrame& f : row.frames) {
                FollowSimulationFrame kept = f;
                kept.image = cv::Mat(); // the pixels are not needed here
                run.frames.push_back(std::move(kept));
            }
        },
        &run.summary, &error);
    if (!ran) {
        qFatal("%s", qPrintable(error));
    }
    return run;
}

/** The identities the agents on robot @p robot had over the run. */
std::set<int> identitiesOf(const MultiRun& run, int robot)
{
    std::set<int> ids;
    for (const FollowSimulationFrame& f : run.frames) {
        for (size_t i = 0; i < f.agents.size(); ++i) {
            if (f.agentRobots[i] == robot) {
                ids.insert(f.agents[i].id);
            }
        }
    }
    return ids;
}

double recall(const FollowSimulationSummary& s, int robot)
{
    return s.visibleFrames[size_t(robot)]
        ? double(s.agentFrames[size_t(robot)]) / s.visibleFrames[size_t(robot)]
        : 0.0;
}

} // namespace

class TestMultiRobot : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void crossingRobotsKeepApart()
    {
        SimRobots::Options o;
        o.robots = 4;
        o.seed = 3;
        SimRobots robots(o);
        QCOMPARE(robots.robotCount(), 4);
        QCOMPARE(SimRobots().robotPoses().size(), size_t(1));
        double closest = 1e9;
        int sideChanges = 0;
        double lastSide = 0;
        for (std::int64_t ms = 0; ms <= 60000; ms += 50) {
            robots.advance(ms);
            std::vector<Pose2D> all = robots.robotPoses();
            all.push_back(robots.followerPose());
            for (size_t a = 0; a < all.size(); ++a) {
                for (size_t b = a + 1; b < all.size(); ++b) {
                    closest
                        = std::min(closest, std::hypot(all[a].x - all[b].x, all[a].y - all[b].y));
                }
            }
            // Robot 1's side of the line from the follower to the leader.
            const Pose2D& f = robots.followerPose();
            const Pose2D& l = robots.leaderPose();
            const Pose2D& r = all[1];
            const double side = (l.x - f.x) * (r.y - f.y) - (l.y - f.y) * (r.x - f.x);
            sideChanges += lastSide != 0 && (side > 0) != (lastSide > 0);
            lastSide = side;
        }
        // Centres at least 0.55 m apart: the bodies (about 0.4 m long) never touch.
        QVERIFY2(closest >= 0.55, qPrintable(QString::number(closest)));
        // 60 s of swings of 14-20 s: robot 1 crosses the line of sight again and again.
        QVERIFY2(sideChanges >= 5, qPrintable(QString::number(sideChanges)));
    }

    void rendersNearerRobotsInFront()
    {
        SimWorld world(4);
        const Pose2D follower{0, 0, 0};
        const Pose2D far{2.2, 0.0, 0.0};
        const Pose2D nearRobot{1.2, 0.05, 1.5708};
        // The nearer robot listed second or first: the z-buffer, not the order, decides.
        for (const bool nearFirst : {false, true}) {
            const std::vector<Pose2D> poses = nearFirst ? std::vector<Pose2D>{nearRobot, far}
                                                        : std::vector<Pose2D>{far, nearRobot};
            const SimFrame frame = world.renderRobots(follower, poses, 0);
            QCOMPARE(frame.robots.size(), size_t(2));
            const RobotInFrame& hidden = frame.robots[nearFirst ? 1 : 0];
            const RobotInFrame& front = frame.robots[nearFirst ? 0 : 1];
            QVERIFY2(hidden.truth.visibleFraction < 0.6,
                qPrintable(QString::number(hidden.truth.visibleFraction)));
            QVERIFY(front.truth.visibleFraction > 0.99);
            QVERIFY(front.truth.visiblePixels > 3 * hidden.truth.visiblePixels);
            QVERIFY(front.geometry.distanceCm < hidden.geometry.distanceCm);
        }
        // Alone, the far robot shows whole.
        const SimFrame alone = world.renderRobots(follower, {far}, 0);
        QVERIFY(alone.truth.visibleFraction > 0.99);
        QCOMPARE(alone.robots.size(), size_t(1));
    }

    void identitiesThroughACrossing()
    {
        const MultiRun run = runWorld(2, 14.0);
        const FollowSimulationSummary& s = run.summary;
        // Robot 1 passed between follower and leader: the leader hidden for a while.
        int hiddenFrames = 0;
        int heldWhileHidden = 0;
        for (const FollowSimulationFrame& f : run.frames) {
            if (f.robots.size() == 2 && f.robots[0].truth.visibleFraction < 0.5
                && f.robots[1].truth.visible) {
                ++hiddenFrames;
                // Its agent is kept on its filters' prediction, not dropped.
                heldWhileHidden += std::any_of(f.agents.begin(), f.agents.end(),
                    [](const TrackedAgent& a) { return a.id == 0; });
            }
        }
        QVERIFY2(hiddenFrames >= 3, qPrintable(QString::number(hiddenFrames)));
        QCOMPARE(heldWhileHidden, hiddenFrames);
        // The leader is agent 0 before and after the crossing, robot 1 never gets its identity.
        QCOMPARE(identitiesOf(run, 0), std::set<int>{0});
        const std::set<int> crossing = identitiesOf(run, 1);
        QVERIFY(!crossing.empty());
        QVERIFY(!crossing.count(0));
        QCOMPARE(s.identitySwaps, 0);
        QVERIFY2(recall(s, 0) >= 0.9, qPrintable(QString::number(recall(s, 0))));
        QVERIFY2(recall(s, 1) >= 0.3, qPrintable(QString::number(recall(s, 1))));
        // The leader (the nearest at the start) followed all along, through the crossing.
        QCOMPARE(s.leaderRobot, 0);
        QCOMPARE(s.leaderId, 0);
        QCOMPARE(s.leaderChoices, 1);
        QVERIFY2(s.within10Percent >= 80, qPrintable(QString::number(s.within10Percent)));
    }

    void threeRobotsAndAChosenLeader()
    {
        const MultiRun nearest = runWorld(3, 14.0);
        const FollowSimulationSummary& s = nearest.summary;
        QCOMPARE(s.leaderRobot, 0);
        QCOMPARE(s.leaderChoices, 1);
        QCOMPARE(identitiesOf(nearest, 0), std::set<int>{0});
        QVERIFY(recall(s, 0) >= 0.9);
        QVERIFY2(recall(s, 2) >= 0.5, qPrintable(QString::number(recall(s, 2))));
        // Measured: one identity lost within the drop time in these 14 s (robot 2 hidden
        // behind the leader while it moves on); more is a regression.
        QVERIFY2(s.identitySwaps <= 1, qPrintable(QString::number(s.identitySwaps)));
        QVERIFY2(s.within10Percent >= 80, qPrintable(QString::number(s.within10Percent)));
        // Robot 2 (beyond the leader, in view from the start) has the other first identity.
        const std::set<int> ids = identitiesOf(nearest, 2);
        QVERIFY(!ids.empty());
        const int other = *ids.begin();
        QVERIFY(other != 0);
        // Chosen by that identity, it is robot 2 the follower takes as its leader.
        const MultiRun chosen = runWorld(3, 4.0, other);
        QCOMPARE(chosen.summary.leaderRobot, 2);
        QCOMPARE(chosen.summary.leaderId, other);
    }

    void leaderFollowedOnTheCircleWhileRobotsPass()
    {
        // `follow --sim --robots 3 --duration 60` (seed 1, the circle). At 40 s the leader's
        // cascades give a window on part of it, then robot 1 hides it for 1.5 s while robot 2
        // passes behind: its agent must keep the robot's size (not the part's) and not take
        // robot 2, and once dropped the leader is taken up again within its filters' spread.
        const MultiRun run = runWorld(3, 60.0, -1, TrajectoryKind::Circle);
        const FollowSimulationSummary& s = run.summary;
        qInfo("within 10 cm %.1f %%, recall of the leader %.3f", s.within10Percent, recall(s, 0));
        QCOMPARE(s.leaderRobot, 0);
        QCOMPARE(s.leaderOnOtherRobot, 0);
        // Measured 83.2 % (the README); 58.6 % when the agent took the part's size.
        QVERIFY2(s.within10Percent >= 75, qPrintable(QString::number(s.within10Percent)));
        QVERIFY2(recall(s, 0) >= 0.8, qPrintable(QString::number(recall(s, 0))));
    }

    void cliRendersARowPerRobot()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("three"));
        const ProcessRun r = runProcess(QStringLiteral(TANDEM_CLI),
            {QStringLiteral("render"), QStringLiteral("--out"), out, QStringLiteral("--count"),
                QStringLiteral("60"), QStringLiteral("--seed"), QStringLiteral("3"),
                QStringLiteral("--sequence"), QStringLiteral("--trajectory"),
                QStringLiteral("line"), QStringLiteral("--robots"), QStringLiteral("3")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile csv(QDir(out).filePath(QStringLiteral("truth.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split(u'\n', Qt::SkipEmptyParts);
        QVERIFY(lines[0].endsWith(QStringLiteral(",light,light_level,robot")));
        QCOMPARE(lines.size(), 1 + 3 * 60);
        int visible = 0;
        for (int i = 1; i < lines.size(); ++i) {
            const QStringList f = lines[i].split(u',');
            QCOMPARE(f.last(), QString::number((i - 1) % 3));
            QCOMPARE(
                f[0], QStringLiteral("images/%1.png").arg((i - 1) / 3, 6, 10, QLatin1Char('0')));
            visible += f[1] == QLatin1String("1");
        }
        QString error;
        const auto dataset
            = ImglabDataset::load(QDir(out).filePath(QStringLiteral("dataset.xml")), &error);
        QVERIFY2(dataset, qPrintable(error));
        int boxes = 0;
        for (const ImglabImage& image : dataset->images) {
            boxes += int(image.boxes.size());
        }
        QCOMPARE(boxes, visible);
        QVERIFY(visible > 60); // more than one robot in most frames

        QVERIFY(refusalProblem(
            runProcess(QStringLiteral(TANDEM_CLI),
                {QStringLiteral("render"), QStringLiteral("--out"), out, QStringLiteral("--count"),
                    QStringLiteral("2"), QStringLiteral("--seed"), QStringLiteral("1"),
                    QStringLiteral("--robots"), QStringLiteral("2")}),
            QStringLiteral("--robots goes with --sequence"))
                    .isEmpty());
        QVERIFY(refusalProblem(runProcess(QStringLiteral(TANDEM_CLI),
                                   {QStringLiteral("follow"), QStringLiteral("--sim"),
                                       QStringLiteral("--leader"), QStringLiteral("1")}),
            QStringLiteral("--leader"))
                    .isEmpty());
        QVERIFY(refusalProblem(runProcess(QStringLiteral(TANDEM_CLI),
                                   {QStringLiteral("follow"), QStringLiteral("--sim"),
                                       QStringLiteral("--robots"), QStringLiteral("5")}),
            QStringLiteral("--robots"))
                    .isEmpty());
    }

    void cliFollowPrintsTheAgentsFigures()
    {
        const ProcessRun r = runProcess(QStringLiteral(TANDEM_CLI),
            {QStringLiteral("follow"), QStringLiteral("--sim"), QStringLiteral("--robots"),
                QStringLiteral("2"), QStringLiteral("--trajectory"), QStringLiteral("line"),
                QStringLiteral("--duration"), QStringLiteral("4")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // The one-leader lines first, unchanged, then the agents'.
        QVERIFY(r.out.startsWith(QStringLiteral("filter=ekf trajectory=line")));
        QVERIFY2(
            r.out.contains(QStringLiteral("robots=2 leader_id=0 leader_robot=0 leader_choices=1")),
            qPrintable(r.out));
        QVERIFY(r.out.contains(QStringLiteral("identity_switches_per_min=")));
        QVERIFY(r.out.contains(QStringLiteral("\nrobot=0 visible_frames=")));
        QVERIFY(r.out.contains(QStringLiteral("\nrobot=1 visible_frames=")));
    }
};

QTEST_APPLESS_MAIN(TestMultiRobot)
#include "testmultirobot.moc"
