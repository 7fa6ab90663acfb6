#pragma once

#include <cstdint>
#include <vector>

#include "sim/kinematics.h"

namespace tandem {

/**
 * @brief The robots of the simulated world besides the leader and the follower: each one
 *        shuttles across the follower's line of sight to the leader, so that it passes in
 *        front of the leader (robot 1, between follower and leader) or behind it (robot 2 one
 *        metre beyond the leader, robot 3 two metres), again and again.
 *
 * Robot k's place is defined on the line from the follower to the leader: a point of that
 * line (for robot 1 0.4 of the way from the leader to the follower, at least 0.55 m from the
 * leader; 1 m and 2 m past the leader for robots 2 and 3) moved
 * sideways by \f$A_k \cos(2\pi t / P_k)\f$; its heading is the direction it last moved. Their
 * distance from the follower, the leader and each other along the line (0.55 m and more
 * between centres, 0.3 m between bodies at the follow set point) keeps them from colliding by
 * construction: no route meets another.
 * Amplitude (1.2-1.5 m), period (14-20 s) and which side each starts on are drawn from the
 * seed; each starts at the far end of its swing, robot 1 out of the camera's view.
 */
class CrossingRobots
{
public:
    /** @brief The most robots the world holds, the leader included. */
    static constexpr int kMaxRobots = 4;

    /** @param robots the world's robots, the leader included (1: none here) */
    CrossingRobots(int robots, std::uint32_t seed);

    /** @brief Moves every robot to its place at @p tS for a follower at @p follower and a
     *         leader at @p leader. */
    void update(double tS, const Pose2D& follower, const Pose2D& leader);

    /** @brief The robots 1..N-1 (index 0 is robot 1), as of the last update(). */
    const std::vector<Pose2D>& poses() const { return m_poses; }
    int count() const { return int(m_poses.size()); }

private:
    struct Route
    {
        double along = 0;       ///< m from the leader towards the follower (negative: beyond)
        double fraction = 0;    ///< of the follower-leader distance, added to along
        double minAlong = -1e9; ///< along at least this, m
        double amplitudeM = 0;
        double periodS = 0;
        double side = 1; ///< +1 starts to the line's left, -1 to its right
    };
    Pose2D place(const Route& route, double tS, const Pose2D& follower, const Pose2D& leader) const;

    std::vector<Route> m_routes;
    std::vector<Pose2D> m_poses;
    bool m_started = false;
};

} // namespace tandem
