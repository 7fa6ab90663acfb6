#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>

#include <opencv2/core/mat.hpp>

#include <QString>

#include "control/agenttracker.h"
#include "control/followcontroller.h"
#include "detection/detectorfactory.h"
#include "control/followloop.h"
#include "detection/detectionresult.h"
#include "detection/searchoptions.h"
#include "sim/kinematics.h"
#include "sim/simworld.h"

namespace tandem {

class Detector;

/** @brief `tandem-cli follow --sim`: the closed loop in the simulated world. */
struct FollowSimulationOptions
{
    TrajectoryKind trajectory = TrajectoryKind::Circle;
    double durationS = 60.0;
    std::uint32_t seed = 1;
    QString cascadeDir; ///< the bank the follower detects with (its five wifi_*.xml)
    /** What the follower detects with instead of cascadeDir's five (a BoW model); empty: those. */
    DetectorSpec detector;
    FollowOptions follow;
    double cameraFps = 15.0;
    int cameraDelayMs = 250;
    double judgedAfterS = 5.0; ///< the summary leaves out the start
    /** Instead of the cascades' window, the one the true distance and offset give (at the
     *  capture time, at the frame rate): the loop's own limit, without detection errors. */
    bool idealDetections = false;
    /** Pace the run at this many simulated seconds per wall second (1: real time, for a live
     *  view); 0: as fast as it computes. */
    double realTimeFactor = 0.0;
    /** Set from another thread to end the run after the current period. */
    const std::atomic<bool>* stop = nullptr;
    /** Called before each frame's detection, e.g. to apply thresholds a user just moved. */
    std::function<void(Detector&)> beforeDetection;
    /** Called before each control period's step, e.g. to apply a set point just changed. */
    std::function<void(FollowController&)> beforeStep;
    SearchOptions search;     ///< how the cascades search (the defaults: the paper's)
    DecisionOptions decision; ///< when the selected cascade is a hit
    /** Robots in the world, the leader (robot 0) included; the others cross the follower's
     *  line of sight (CrossingRobots). More than one turns on SearchOptions::agents. */
    int robots = 1;
    /** With agents: the identity of the agent to follow (AgentTracker's); -1: the nearest
     *  confirmed agent when the first is confirmed. */
    int leaderId = -1;
    AgentTrackerOptions tracker; ///< with agents (its calibration is follow's)
    /** With agents: set from another thread to the identity to follow from the next frame on
     *  (a click on an agent in the window); -1 or an identity not tracked: no change. */
    const std::atomic<int>* requestedLeader = nullptr;
};

/** @brief A camera frame that arrived in a control period, with what the cascades made of it. */
struct FollowSimulationFrame
{
    cv::Mat image;              ///< as the detector saw it (8-bit BGR)
    std::int64_t captureMs = 0; ///< simulated time the scene was captured
    FrameDetection detection;   ///< empty with idealDetections
    /** The box a cascade should find (the renderer's LeaderTruth::windowBox, the box the data
     *  sets label) when the leader is visible in the frame. */
    std::optional<cv::Rect> trueBox;
    /** With agents: every agent tracked after this frame (AgentTracker). */
    std::vector<TrackedAgent> agents;
    /** With agents: the identity followed, -1 before one is chosen. */
    int leaderId = -1;
    /** With agents: the robot (0 the leader, ...) each agent of this frame was matched to by
     *  its true window (-1: none), parallel to agents. */
    std::vector<int> agentRobots;
    /** With agents: every robot's truth in this frame (SimFrame::robots). */
    std::vector<RobotInFrame> robots;
};

/** @brief One control period of the run, truth beside what the follower knew. */
struct FollowSimulationRow
{
    double tS = 0;
    double trueDistanceCm = 0;
    double trueOffsetCm = 0;
    double trueYawDeg = 0;
    /** The loop's period: the estimates, the command sent, the odometry read. */
    FollowTick tick;
    QString viewClass; ///< decided by the cascades this period; empty without a detection
    /** The yaw from the class, battery colours and hubs of this period's detection, if any. */
    std::optional<double> estimatedYawDeg;
    double capturedYawDeg = 0; ///< the true yaw when that frame was taken
    /** The true distance and offset when this period's detection's frame was taken (what a
     *  perfect detector would have measured), if the period has a detection. */
    std::optional<double> capturedDistanceCm;
    std::optional<double> capturedOffsetCm;
    std::vector<FollowSimulationFrame> frames; ///< the frames that arrived this period, in order
};

/** @brief RMSE against the truth now of the raw measurement and the two filtered paths. */
struct PathRmse
{
    double raw = 0;
    double median = 0;
    double ekf = 0;
};

/** @brief What a run amounted to, over the periods after judgedAfterS. */
struct FollowSimulationSummary
{
    int periods = 0;
    int detections = 0;         ///< periods with a new detection
    double within10Percent = 0; ///< % of periods with |true distance - set point| <= 10 cm
    double within5Percent = 0;
    double trueDistanceRmsErrorCm = 0; ///< true distance against the set point
    /** Over the periods with a new detection (raw has a value only there): the measurement,
     *  and the filtered estimates in the same periods; cm. */
    PathRmse distance;
    PathRmse offset;
    /** Over every judged period once there was a detection: the raw measurement held since its
     *  detection, and the estimates (what each path acts on); cm. */
    PathRmse everyPeriodDistance;
    PathRmse everyPeriodOffset;
    int yawEstimates = 0;         ///< detections with a yaw estimate
    double medianYawErrorDeg = 0; ///< against the yaw when each frame was taken
    double seconds = 0;           ///< wall time of the run

    /** With agents (several robots). The robot the chosen agent was when it was chosen, whose
     *  truth the figures above are then against. */
    int leaderRobot = 0;
    int leaderId = -1;     ///< the identity followed (its last, if it had to be re-chosen)
    int leaderChoices = 0; ///< how often a leader was chosen (1: never lost)
    int identities = 0;    ///< identities handed out
    /** Frames the followed agent was seen in, and of those the ones in which it was on another
     *  robot than leaderRobot (its true window's): the follower following the wrong robot. */
    int leaderFrames = 0;
    int leaderOnOtherRobot = 0;
    /** Per robot: frames it was in view in (as a data set's box that is not ignored: its
     *  window wholly in the frame, kMinVisibleFraction of it unhidden) and frames in which a
     *  seen agent was on it (true window IoU >= 0.3): recall per agent. */
    std::vector<int> visibleFrames;
    std::vector<int> agentFrames;
    /** A robot's agent changing identity from one frame where it is found to the next (the
     *  CLEAR-MOT count: a robot back in view after its agent was dropped counts too). */
    int identitySwitches = 0;
    /** Of those, the ones within AgentTrackerOptions::dropAfterFrames frames of the robot's
     *  last finding: identities the tracker should have kept. */
    int identitySwaps = 0;
    double framesS = 0;      ///< simulated seconds the frames spanned
    int frames = 0;          ///< camera frames detected
    double meanDetectMs = 0; ///< detection's wall time per frame
};

/**
 * @brief Runs the loop: every 50 ms the follower's odometry and the newest detection go into
 *        the controller and its command drives the simulated follower through the Wifibot
 *        protocol; frames come at cameraFps, each showing the scene cameraDelayMs ago.
 * @param onRow called for every period; may be empty
 * @param error names the cascade folder on failure
 */
bool runFollowSimulation(const FollowSimulationOptions& options,
    const std::function<void(const FollowSimulationRow&)>& onRow, FollowSimulationSummary* summary,
    QString* error);

} // namespace tandem
