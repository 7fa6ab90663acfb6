#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "sim/simrobots.h"
#include "sim/simworld.h"

namespace tandem {

/**
 * @brief The whole simulated world in one process, on a simulated clock: the two robots, the
 *        follower's camera with its pipeline delay, its frame rate, the control period.
 *
 * Nothing here waits for wall time: advance() moves the clock, so a 60 s drive runs as fast as
 * the renders allow. The in-process robot link and frame source both work on a session.
 */
class SimSession
{
public:
    struct Options
    {
        SimRobots::Options robots;
        std::uint32_t seed = 1;
        double cameraFps = 15.0;
        int cameraDelayMs = 250;
    };

    explicit SimSession(Options options);

    /** @brief Moves the clock forward by @p ms (robots, watchdog, pose history). */
    void advance(std::int64_t ms);
    std::int64_t nowMs() const { return m_nowMs; }

    SimRobots& robots() { return m_robots; }
    const SimRobots& robots() const { return m_robots; }
    const Options& options() const { return m_options; }

    /**
     * @brief What the camera delivers now: the scene as it was cameraDelayMs ago, rendered,
     *        with its truth (taken at that same moment).
     * @param captureMs set to the capture time
     */
    SimFrame cameraFrame(std::int64_t* captureMs = nullptr);

    /** @brief The robots' poses at @p ms (at most the delay plus a second back). */
    std::pair<Pose2D, Pose2D> posesAt(std::int64_t ms) const;
    /** @brief Every robot but the follower at @p ms, the leader first (SimRobots::robotPoses). */
    std::vector<Pose2D> robotsAt(std::int64_t ms) const;

private:
    struct Sample
    {
        std::int64_t ms;
        Pose2D follower;
        Pose2D leader;
        std::vector<Pose2D> others; ///< the crossing robots
    };
    const Sample& sampleAt(std::int64_t ms) const;

    Options m_options;
    SimRobots m_robots;
    SimWorld m_world;
    std::deque<Sample> m_history;
    std::int64_t m_nowMs = 0;
    int m_frameIndex = 0;
};

} // namespace tandem
