#include "robot/odometry.h"

namespace tandem {

namespace {

/** b - a for counters that wrap at 2^32. */
std::int64_t ticksBetween(std::int32_t a, std::int32_t b)
{
    return std::int32_t(std::uint32_t(b) - std::uint32_t(a));
}

} // namespace

OdometryTracker::OdometryTracker(double ticksPerMetre)
    : m_ticksPerMetre(ticksPerMetre)
{ }

std::optional<WheelMotion> OdometryTracker::add(const wifibot::Reply& reply, double timeS)
{
    const Sample now{reply.leftOdometry, reply.rightOdometry, timeS};
    std::optional<WheelMotion> motion;
    if (m_last && timeS > m_last->timeS) {
        const double dt = timeS - m_last->timeS;
        const double cmPerTick = 100.0 / m_ticksPerMetre;
        motion = WheelMotion{double(ticksBetween(m_last->left, now.left)) * cmPerTick / dt,
            double(ticksBetween(m_last->right, now.right)) * cmPerTick / dt, dt};
    }
    if (!m_last || timeS > m_last->timeS) {
        m_last = now;
    }
    return motion;
}

} // namespace tandem
