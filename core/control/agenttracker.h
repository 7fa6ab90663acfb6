#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "control/followcontroller.h"
#include "detection/decision.h"
#include "estimation/ekf.h"
#include "estimation/profilefile.h"

namespace tandem {

/** @brief How AgentTracker keeps identities; the defaults are the ones measured in the README
 *         ("Several robots"). */
struct AgentTrackerOptions
{
    /** The camera's distance profiles, as the follow loop ranges with them. */
    DistanceCalibration calibration;
    /** Time between frames, s: the period of each agent's EKFs. */
    double framePeriodS = 1.0 / 15.0;
    /** A detection is assigned to an agent only when its window and the agent's predicted
     *  window overlap by at least this intersection over union. */
    double minIou = 0.1;
    /** ... and only when their widths are within this factor of each other: a nearer robot
     *  passing in front of an agent's prediction overlaps it but is much larger. */
    double maxSizeRatio = 1.5;
    /** A new agent gets its identity once seen in this many frames in a row; before that a
     *  single miss drops it (a cascade's stray cluster is no robot). */
    int confirmFrames = 2;
    /** An agent not seen for this many frames is dropped: seen again, it is a new identity.
     *  Before that its filters' prediction may claim it back. 2 s: a robot crossing between
     *  follower and leader hides the leader for up to 1.5 s in the simulated world. */
    int dropAfterFrames = 30;
    bool useRow = true; ///< the distance EKFs also observe the window's row (FollowOptions)
    /** A detection whose width and row ranges differ by more than this factor ranges for no
     *  filter (FollowOptions::maxRangeRatio). */
    double maxRangeRatio = 1.25;
    double rowVariancePx2 = 2.0;
};

/** @brief One agent as the tracker knows it after a frame. */
struct TrackedAgent
{
    int id = -1;           ///< 0, 1, ... in the order agents were confirmed; -1 not yet
    cv::Rect box;          ///< its last detected window
    cv::Rect predictedBox; ///< where its filters put it in this frame, before the update
    bool seen = false;     ///< detected in this frame
    int missed = 0;        ///< frames in a row it was not detected
    int hits = 0;          ///< frames it was detected in
    ViewClass viewClass = ViewClass::Unknown;
    std::optional<double> yawDeg; ///< of its last detection, when the image told it
    /** Its last detection as the follow loop takes it (FollowLoop::addMeasurement()). */
    FollowMeasurement measurement;
    std::optional<double> rawDistanceCm; ///< its last whole (unpartial) window's width range
    double distanceCm = 0; ///< its distance EKF's estimate (0 before a ranged detection)
    double offsetCm = 0;   ///< its offset EKF's estimate
    bool ranged = false;   ///< its distance EKF has started
    /** Its last detection ranged its distance filter (rangeMeasurement(): whole, consistent). */
    bool lastRanged = false;
    /** The standard deviations of those two estimates, cm (their EKFs' covariance): they grow
     *  while the agent is unseen. */
    double distanceSdCm = 0;
    double offsetSdCm = 0;
};

/**
 * @brief Identities for the agents of successive frames (several robots, beyond the paper):
 *        each agent with its own pair of the paper's EKFs (DistanceEkf, OffsetEkf), assigned
 *        to the frame's detections by the Hungarian method on the overlap of its predicted
 *        window with theirs.
 *
 * Each frame: every agent's filters predict one frame ahead with the follower's wheel motion
 * (the EKFs' own system models) and the predicted distance and offset place its window (its
 * last window's row; its width scaled by the predicted change of distance, or after a window
 * that ranged nothing the width the profile gives the predicted distance; the predicted centre);
 * the cost of a pair is 1 - IoU, pairs below AgentTrackerOptions::minIou or with widths beyond
 * maxSizeRatio are not assigned; assigned agents update their filters with the detection's
 * width and row (unless it is partial or they disagree, rangeMeasurement()) and offset, the
 * others predict only. An unassigned detection starts a tentative agent, which gets the next
 * identity after confirmFrames frames in a row; an agent missed dropAfterFrames frames is dropped.
 */
class AgentTracker
{
public:
    explicit AgentTracker(AgentTrackerOptions options = {});

    /**
     * @brief One frame's agents.
     * @param image the frame (8-bit BGR), for each agent's yaw (measureAgent())
     * @param detections the frame's agents (FrameDetection::agents)
     * @param wheels the follower's wheel speeds over the frame's interval (cm/s); none: still
     * @return every agent tracked after this frame, confirmed ones first by identity
     */
    const std::vector<TrackedAgent>& update(const cv::Mat& image,
        const std::vector<AgentDetection>& detections, double leftCmS = 0, double rightCmS = 0);

    const std::vector<TrackedAgent>& agents() const { return m_agents; }
    /** @brief The confirmed agent of identity @p id, or null. */
    const TrackedAgent* find(int id) const;
    /** @brief Identities handed out so far. */
    int identities() const { return m_nextId; }
    void reset();

private:
    struct Filters
    {
        DistanceEkf distance;
        OffsetEkf offset;
    };
    Filters makeFilters() const;
    cv::Rect predictBox(const TrackedAgent& agent, const Filters& predicted) const;

    AgentTrackerOptions m_options;
    std::vector<TrackedAgent> m_agents;
    std::vector<Filters> m_filters; ///< parallel to m_agents
    int m_nextId = 0;
    double m_frameCentreX = 320.0;
};

} // namespace tandem
