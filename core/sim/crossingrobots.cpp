#include "sim/crossingrobots.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace tandem {

CrossingRobots::CrossingRobots(int robots, std::uint32_t seed)
{
    std::mt19937 rng(seed * 747796405u + 2891336453u);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int others = std::clamp(robots, 1, kMaxRobots) - 1;
    for (int k = 1; k <= others; ++k) {
        Route r;
        if (k == 1) {
            // Between follower and leader, nearer the leader: at 0.9 m of a 1.6 m follow the
            // camera still sees it whole when it crosses the middle of the image.
            r.fraction = 0.4;
            r.minAlong = 0.55;
        } else {
            r.along = -1.0 * (k - 1); // beyond the leader
        }
        r.amplitudeM = 1.2 + 0.3 * u(rng);
        r.periodS = 14.0 + 6.0 * u(rng);
        r.side = u(rng) < 0.5 ? -1.0 : 1.0;
        m_routes.push_back(r);
    }
    m_poses.resize(m_routes.size());
}

Pose2D CrossingRobots::place(
    const Route& r, double tS, const Pose2D& follower, const Pose2D& leader) const
{
    const double dx = follower.x - leader.x;
    const double dy = follower.y - leader.y;
    const double length = std::max(std::hypot(dx, dy), 1e-6);
    // Unit vector from the leader towards the follower, and its left normal.
    const double ux = dx / length;
    const double uy = dy / length;
    const double along = std::max(r.minAlong, r.along + r.fraction * length);
    const double lateral
        = r.side * r.amplitudeM * std::cos(2.0 * std::numbers::pi * tS / r.periodS);
    return {leader.x + along * ux - lateral * uy, leader.y + along * uy + lateral * ux, 0.0};
}

void CrossingRobots::update(double tS, const Pose2D& follower, const Pose2D& leader)
{
    for (size_t i = 0; i < m_routes.size(); ++i) {
        Pose2D p = place(m_routes[i], tS, follower, leader);
        if (!m_started) {
            // Facing the way the swing will take it: across the line of sight.
            const Pose2D next = place(m_routes[i], tS + 0.1, follower, leader);
            p.theta = std::atan2(next.y - p.y, next.x - p.x);
        } else {
            const Pose2D& was = m_poses[i];
            const double moved = std::hypot(p.x - was.x, p.y - was.y);
            p.theta = was.theta;
            if (moved > 1e-4) {
                // Along the motion, forwards or backwards, whichever turns it less: at the
                // end of a swing it backs instead of spinning round on the spot.
                double heading = std::atan2(p.y - was.y, p.x - was.x);
                if (std::cos(heading - was.theta) < 0) {
                    heading += std::numbers::pi;
                }
                p.theta = std::atan2(std::sin(heading), std::cos(heading));
            }
        }
        m_poses[i] = p;
    }
    m_started = true;
}

} // namespace tandem
