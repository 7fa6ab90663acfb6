#pragma once

#include <cstdint>

#include <vector>

#include "robot/wifibotprotocol.h"
#include "sim/crossingrobots.h"
#include "sim/kinematics.h"

namespace tandem {

/**
 * @brief The robots of the simulated world: the leader on its trajectory, the follower
 *        obeying Wifibot commands with the firmware's watchdog, and Options::robots - 1 more
 *        robots crossing the follower's line of sight to the leader (CrossingRobots).
 *
 * Time is given by the caller in milliseconds, so that tests drive it by hand. The follower's
 * speeds are taken as wheel speeds in ticks per 50 ms in both the closed- and open-loop modes
 * (the simulation has no motor model to tell them apart).
 */
class SimRobots
{
public:
    struct Options
    {
        TrajectoryKind trajectory = TrajectoryKind::Circle;
        std::uint32_t seed = 1;
        double startDistanceM = 1.6; ///< leader ahead of the follower at the start
        int watchdogMs = 100;        ///< motors stop this long after the last valid command
        double encoderNoiseTicks = 0.5;
        bool leaderMoves = true;
        /** Robots in the world besides the follower, the leader (robot 0) included (1-4). */
        int robots = 1;
    };

    explicit SimRobots(Options options);
    SimRobots();

    /** @brief A valid command arrived at @p nowMs: the follower's new wheel speeds. */
    void command(const wifibot::Command& command, std::int64_t nowMs);

    /** @brief Moves both robots forward to @p nowMs (in steps of at most 10 ms). */
    void advance(std::int64_t nowMs);

    /** @brief The follower's state in the firmware's reply. */
    wifibot::Reply reply() const;

    const Pose2D& followerPose() const { return m_follower.pose(); }
    const Pose2D& leaderPose() const { return m_leader.pose(); }
    /** @brief Every robot but the follower: the leader (robot 0) first, then the crossing
     *         ones. */
    std::vector<Pose2D> robotPoses() const;
    int robotCount() const { return 1 + m_others.count(); }
    /** @brief True while the watchdog keeps the follower's motors stopped. */
    bool stoppedByWatchdog() const { return m_watchdogTripped; }
    std::int64_t nowMs() const { return m_nowMs; }

private:
    Options m_options;
    DiffDrive m_follower;
    DiffDrive m_leader;
    LeaderTrajectory m_trajectory;
    CrossingRobots m_others;
    wifibot::Command m_command;
    std::int64_t m_lastCommandMs = -1;
    std::int64_t m_startMs = -1;
    std::int64_t m_nowMs = 0;
    bool m_watchdogTripped = true;
};

} // namespace tandem
