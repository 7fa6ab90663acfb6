#include "sim/followsimulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "control/followloop.h"
#include "detection/cascadebank.h"
#include "detection/detector.h"
#include "detection/detectorfactory.h"
#include "detection/orientation.h"
#include "estimation/hungarian.h"
#include "evaluation/cascadeevaluation.h"
#include "estimation/orderstatistics.h"
#include "robot/wifibotprotocol.h"
#include "sim/datasetrenderer.h"
#include "sim/simsession.h"
#include "sim/simworld.h"

namespace tandem {

namespace {

struct Rms
{
    double sum = 0;
    int n = 0;
    void add(double e)
    {
        sum += e * e;
        ++n;
    }
    double value() const { return n ? std::sqrt(sum / n) : 0.0; }
};

/** The three paths' errors against one truth. */
struct PathErrors
{
    Rms raw, median, ekf;
    void add(double rawValue, double medianValue, double ekfValue, double truth)
    {
        raw.add(rawValue - truth);
        median.add(medianValue - truth);
        ekf.add(ekfValue - truth);
    }
    PathRmse value() const { return {raw.value(), median.value(), ekf.value()}; }
};

/** The robot each seen, confirmed agent is on (true window IoU >= 0.3), -1 for none. */
std::vector<int> robotsOfAgents(
    const std::vector<TrackedAgent>& agents, const std::vector<RobotInFrame>& robots)
{
    std::vector<int> robotOf(agents.size(), -1);
    Eigen::MatrixXd cost(Eigen::Index(agents.size()), Eigen::Index(robots.size()));
    for (size_t i = 0; i < agents.size(); ++i) {
        for (size_t r = 0; r < robots.size(); ++r) {
            const bool candidate = agents[i].seen && agents[i].id >= 0 && robots[r].truth.visible;
            cost(Eigen::Index(i), Eigen::Index(r)) = candidate
                ? 1.0 - intersectionOverUnion(agents[i].box, robots[r].truth.windowBox)
                : 1.0;
        }
    }
    const std::vector<int> assigned = hungarianAssignment(cost);
    for (size_t i = 0; i < agents.size(); ++i) {
        if (assigned[i] >= 0 && cost(Eigen::Index(i), assigned[i]) <= 0.7) {
            robotOf[i] = assigned[i];
        }
    }
    return robotOf;
}

/** The agent to follow among the seen, confirmed ones: @p wanted when given; when the
 *  leader was lost (@p lost: its agent as last tracked), the one nearest to its last estimate
 *  if within kRechooseCm, or
 *  three of the estimate's standard deviations, of it in distance and offset (else none: the
 *  follower waits rather than take another robot); else the nearest. */
const TrackedAgent* chooseLeader(
    const std::vector<TrackedAgent>& agents, int wanted, const std::optional<TrackedAgent>& lost)
{
    const TrackedAgent* best = nullptr;
    double bestScore = 0;
    for (const TrackedAgent& a : agents) {
        if (a.id < 0 || !a.seen) {
            continue;
        }
        if (wanted >= 0) {
            if (a.id == wanted) {
                return &a;
            }
            continue;
        }
        // Unranged (cut by the frame's edge) agents come last, by their width.
        double score = a.ranged ? a.distanceCm : 1e6 - a.box.width;
        if (lost) {
            constexpr double kRechooseCm = 50.0;
            const double distanceGate = std::max(kRechooseCm, 3.0 * lost->distanceSdCm);
            const double offsetGate = std::max(kRechooseCm, 3.0 * lost->offsetSdCm);
            if (!a.ranged || !lost->ranged
                || std::fabs(a.distanceCm - lost->distanceCm) > distanceGate
                || std::fabs(a.offsetCm - lost->offsetCm) > offsetGate) {
                continue;
            }
            score = std::hypot(a.distanceCm - lost->distanceCm, a.offsetCm - lost->offsetCm);
        }
        if (!best || score < bestScore) {
            best = &a;
            bestScore = score;
        }
    }
    return best;
}

} // namespace

bool runFollowSimulation(const FollowSimulationOptions& o,
    const std::function<void(const FollowSimulationRow&)>& onRow, FollowSimulationSummary* summary,
    QString* error)
{
    const bool multi = o.robots > 1 || o.search.agents;
    SearchOptions search = o.search;
    search.agents = multi;
    const std::unique_ptr<Detector> detector
        = makeDetector(o.detector.orWifiCascades(o.cascadeDir), search, o.decision, error);
    if (!detector) {
        return false;
    }
    SimSession::Options sessionOptions;
    sessionOptions.robots.trajectory = o.trajectory;
    sessionOptions.robots.seed = o.seed;
    sessionOptions.robots.robots = o.robots;
    sessionOptions.seed = o.seed;
    sessionOptions.cameraFps = o.cameraFps;
    sessionOptions.cameraDelayMs = o.cameraDelayMs;
    SimSession session(sessionOptions);
    FollowLoop loop(o.follow);
    const PinholeCamera camera;
    const double periodS = loop.model().controlPeriodS;
    const auto periodMs = std::int64_t(std::lround(periodS * 1000));
    const double frameMs = 1000.0 / o.cameraFps;

    *summary = {};
    const auto started = std::chrono::steady_clock::now();
    loop.addReply(session.robots().reply(), 0.0);
    double nextFrameMs = 0;
    Rms truthError;
    PathErrors distance, offset, everyDistance, everyOffset;
    std::optional<double> heldDistance, heldOffset;
    int judged = 0, within10 = 0, within5 = 0;
    StreamingQuantile yawErrors(0.0, 180.0, 0.01);
    // Several robots: the agents' identities, the one followed, and how they fared.
    AgentTrackerOptions trackerOptions = o.tracker;
    trackerOptions.calibration = o.follow.calibration;
    trackerOptions.framePeriodS = 1.0 / o.cameraFps;
    trackerOptions.useRow = o.follow.useRow;
    trackerOptions.rowVariancePx2 = o.follow.rowVariancePx2;
    trackerOptions.maxRangeRatio = o.follow.maxRangeRatio;
    AgentTracker tracker(trackerOptions);
    int leaderId = -1;
    int leaderRobot = 0;
    std::optional<TrackedAgent> lostLeader; ///< the followed agent as last tracked
    WheelMotion wheels;
    std::vector<int> lastIdOfRobot(size_t(std::max(1, o.robots)), -1);
    std::vector<int> lastFoundFrame(size_t(std::max(1, o.robots)), 0);
    summary->visibleFrames.assign(size_t(std::max(1, o.robots)), 0);
    summary->agentFrames.assign(size_t(std::max(1, o.robots)), 0);
    double detectMsSum = 0;
    double firstFrameS = -1;
    double lastFrameS = 0;
    const int periods = int(std::lround(o.durationS / periodS));
    for (int k = 0; k < periods; ++k) {
        if (o.stop && o.stop->load()) {
            break;
        }
        if (o.realTimeFactor > 0) {
            std::this_thread::sleep_until(started
                + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(k * periodS / o.realTimeFactor)));
        }
        FollowSimulationRow row;
        row.tS = k * periodS;
        while (double(session.nowMs()) >= nextFrameMs) {
            nextFrameMs += frameMs;
            std::int64_t captureMs = 0;
            const SimFrame frame = session.cameraFrame(&captureMs);
            if (o.beforeDetection) {
                o.beforeDetection(*detector);
            }
            const FrameDetection detection
                = o.idealDetections ? FrameDetection{} : detector->detect(frame.image);
            std::optional<cv::Rect> trueBox;
            if (frame.leaderInScene && frame.truth.visible) {
                trueBox = frame.truth.windowBox;
            }
            detectMsSum += detection.detectMs;
            ++summary->frames;
            firstFrameS = firstFrameS < 0 ? captureMs / 1000.0 : firstFrameS;
            lastFrameS = captureMs / 1000.0;
            FollowSimulationFrame simFrame{
                frame.image, captureMs, detection, trueBox, {}, -1, {}, {}};
            const Decision& d = detection.decision;
            if (multi && !o.idealDetections) {
                tracker.update(frame.image, detection.agents, wheels.leftCmS, wheels.rightCmS);
                const std::vector<TrackedAgent>& agents = tracker.agents();
                const std::vector<int> robotOf = robotsOfAgents(agents, frame.robots);
                for (const RobotInFrame& r : frame.robots) {
                    // In view as a data set's unignored box: whole in the frame, hardly hidden.
                    if (r.robot >= int(lastIdOfRobot.size()) || !r.truth.visible
                        || boxIgnored(r.truth, frame.image.size())) {
                        continue;
                    }
                    ++summary->visibleFrames[size_t(r.robot)];
                    const auto on = std::find(robotOf.begin(), robotOf.end(), r.robot);
                    if (on == robotOf.end()) {
                        continue;
                    }
                    ++summary->agentFrames[size_t(r.robot)];
                    const int id = agents[size_t(on - robotOf.begin())].id;
                    int& last = lastIdOfRobot[size_t(r.robot)];
                    if (last >= 0 && last != id) {
                        ++summary->identitySwitches;
                        // Within the drop time the tracker should have kept its identity.
                        summary->identitySwaps += summary->frames - lastFoundFrame[size_t(r.robot)]
                            <= trackerOptions.dropAfterFrames;
                    }
                    last = id;
                    lastFoundFrame[size_t(r.robot)] = summary->frames;
                }
                if (o.requestedLeader) {
                    const int wanted = o.requestedLeader->load();
                    const TrackedAgent* a = tracker.find(wanted);
                    if (a && wanted != leaderId) {
                        const int robot = robotOf[size_t(a - agents.data())];
                        leaderRobot = robot >= 0 ? robot : leaderRobot;
                        leaderId = wanted;
                        ++summary->leaderChoices;
                        lostLeader.reset();
                    }
                }
                if (!tracker.find(leaderId)) {
                    const TrackedAgent* chosen = chooseLeader(
                        agents, summary->leaderChoices == 0 ? o.leaderId : -1, lostLeader);
                    if (chosen) {
                        if (summary->leaderChoices == 0) {
                            const int robot = robotOf[size_t(chosen - agents.data())];
                            leaderRobot = robot >= 0 ? robot : 0;
                        }
                        leaderId = chosen->id;
                        ++summary->leaderChoices;
                        lostLeader.reset();
                    }
                }
                if (const TrackedAgent* leader = tracker.find(leaderId)) {
                    lostLeader = *leader;
                    if (leader->seen) {
                        ++summary->leaderFrames;
                        const int on = robotOf[size_t(leader - agents.data())];
                        summary->leaderOnOtherRobot += on >= 0 && on != leaderRobot;
                        loop.addMeasurement(leader->measurement);
                        row.viewClass = viewClassName(leader->viewClass);
                        const LeaderGeometry& g = frame.robots[size_t(leaderRobot)].geometry;
                        row.capturedDistanceCm = g.distanceCm;
                        row.capturedOffsetCm = g.offsetCm;
                        if (leader->measurement.yawDeg) {
                            row.estimatedYawDeg = leader->measurement.yawDeg;
                            row.capturedYawDeg = g.yawDeg;
                        }
                    }
                }
                simFrame.agents = agents;
                simFrame.leaderId = leaderId;
                simFrame.agentRobots = robotOf;
                simFrame.robots = frame.robots;
                row.frames.push_back(std::move(simFrame));
                continue;
            }
            row.frames.push_back(std::move(simFrame));
            if (o.idealDetections) {
                // The window the leader's true distance and offset give, at capture time:
                // what the loop does with perfect detections (still delayed, at the frame rate).
                const double w = o.follow.calibration.profile.widthPx(frame.geometry.distanceCm);
                FollowMeasurement measurement;
                measurement.widthPx = w;
                measurement.offsetPx
                    = frame.geometry.offsetCm * w / o.follow.calibration.robotWidthCm;
                if (o.follow.calibration.row.valid()) {
                    measurement.centreRowPx
                        = o.follow.calibration.row.rowPx(frame.geometry.distanceCm);
                }
                loop.addMeasurement(measurement);
                row.viewClass = viewClassName(frame.geometry.viewClass);
                row.capturedDistanceCm = frame.geometry.distanceCm;
                row.capturedOffsetCm = frame.geometry.offsetCm;
            } else if (auto m = measureDecision(frame.image, d)) {
                loop.addMeasurement(*m);
                row.viewClass = viewClassName(d.viewClass);
                row.capturedDistanceCm = frame.geometry.distanceCm;
                row.capturedOffsetCm = frame.geometry.offsetCm;
                // The yaw the picture shows, against the truth when it was taken.
                if (m->yawDeg) {
                    row.estimatedYawDeg = m->yawDeg;
                    row.capturedYawDeg = frame.geometry.yawDeg;
                }
            }
        }
        // The simulated robot answers at once: its state is as old as the clock says.
        loop.addReply(session.robots().reply(), session.nowMs() / 1000.0);
        if (o.beforeStep) {
            o.beforeStep(loop.controller());
        }
        row.tick = loop.step();
        if (row.tick.wheels) {
            wheels = *row.tick.wheels;
        }
        session.robots().command(row.tick.command, session.nowMs());

        const LeaderGeometry g = leaderGeometry(camera, session.robots().followerPose(),
            leaderRobot == 0 ? session.robots().leaderPose()
                             : session.robots().robotPoses()[size_t(leaderRobot)]);
        row.trueDistanceCm = g.distanceCm;
        row.trueOffsetCm = g.offsetCm;
        row.trueYawDeg = g.yawDeg;
        if (onRow) {
            onRow(row);
        }
        if (row.tick.step.rawDistanceCm) {
            heldDistance = row.tick.step.rawDistanceCm;
            heldOffset = row.tick.step.rawOffsetCm;
        }
        if (row.tS >= o.judgedAfterS) {
            ++judged;
            const double e = g.distanceCm - o.follow.setPointCm;
            truthError.add(e);
            within10 += std::fabs(e) <= 10.0;
            within5 += std::fabs(e) <= 5.0;
            if (row.estimatedYawDeg) {
                yawErrors.add(angleDifferenceDeg(*row.estimatedYawDeg, row.capturedYawDeg));
            }
            const FollowStep& f = row.tick.step;
            if (f.rawDistanceCm) {
                ++summary->detections;
                distance.add(*f.rawDistanceCm, f.medianDistanceCm, f.ekfDistanceCm, g.distanceCm);
                offset.add(*f.rawOffsetCm, f.medianOffsetCm, f.ekfOffsetCm, g.offsetCm);
            }
            if (heldDistance) {
                everyDistance.add(*heldDistance, f.medianDistanceCm, f.ekfDistanceCm, g.distanceCm);
                everyOffset.add(*heldOffset, f.medianOffsetCm, f.ekfOffsetCm, g.offsetCm);
            }
        }
        session.advance(periodMs);
    }
    // The end of the run: the follower is left standing.
    session.robots().command(wifibot::Command{}, session.nowMs());

    summary->periods = judged;
    summary->within10Percent = judged ? 100.0 * within10 / judged : 0.0;
    summary->within5Percent = judged ? 100.0 * within5 / judged : 0.0;
    summary->trueDistanceRmsErrorCm = truthError.value();
    summary->distance = distance.value();
    summary->offset = offset.value();
    summary->everyPeriodDistance = everyDistance.value();
    summary->everyPeriodOffset = everyOffset.value();
    summary->yawEstimates = int(yawErrors.count());
    summary->medianYawErrorDeg = yawErrors.quantile(0.5);
    summary->leaderRobot = leaderRobot;
    summary->leaderId = leaderId;
    summary->identities = tracker.identities();
    summary->framesS = firstFrameS < 0 ? 0.0 : lastFrameS - firstFrameS;
    summary->meanDetectMs = summary->frames ? detectMsSum / summary->frames : 0.0;
    summary->seconds
        = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return true;
}

} // namespace tandem
