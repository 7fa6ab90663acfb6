#include "sim/simrobots.h"

#include <algorithm>
#include <cmath>

namespace tandem {

SimRobots::SimRobots()
    : SimRobots(Options{})
{ }

SimRobots::SimRobots(Options options)
    : m_options(options)
    , m_leader(WifibotModel{}, Pose2D{options.startDistanceM, 0.0, 0.0})
    , m_trajectory(options.trajectory, options.seed)
    , m_others(options.robots, options.seed)
{
    m_follower.setEncoderNoise(options.encoderNoiseTicks, options.seed * 2654435761u);
}

std::vector<Pose2D> SimRobots::robotPoses() const
{
    std::vector<Pose2D> poses{m_leader.pose()};
    poses.insert(poses.end(), m_others.poses().begin(), m_others.poses().end());
    return poses;
}

void SimRobots::command(const wifibot::Command& command, std::int64_t nowMs)
{
    advance(nowMs);
    m_command = command;
    m_lastCommandMs = nowMs;
    m_watchdogTripped = false;
}

void SimRobots::advance(std::int64_t nowMs)
{
    if (m_startMs < 0) {
        m_startMs = nowMs;
        m_nowMs = nowMs;
        if (m_others.count() > 0) {
            m_others.update(0.0, m_follower.pose(), m_leader.pose());
        }
    }
    const WifibotModel& model = m_follower.model();
    while (m_nowMs < nowMs) {
        const std::int64_t next = std::min(nowMs, m_nowMs + 10);
        // The firmware's watchdog: no valid frame for watchdogMs, motors off.
        if (m_lastCommandMs < 0 || next - m_lastCommandMs > m_options.watchdogMs) {
            m_watchdogTripped = true;
        }
        const double dt = double(next - m_nowMs) / 1000.0;
        const double left = m_watchdogTripped ? 0.0 : model.speedOfTicks(m_command.left);
        const double right = m_watchdogTripped ? 0.0 : model.speedOfTicks(m_command.right);
        m_follower.step(left, right, dt);
        if (m_options.leaderMoves) {
            const auto [l, r] = LeaderTrajectory::wheelSpeeds(
                m_trajectory.at(double(m_nowMs - m_startMs) / 1000.0), model.trackM);
            m_leader.step(l, r, dt);
        }
        m_nowMs = next;
        if (m_others.count() > 0) {
            m_others.update(
                double(m_nowMs - m_startMs) / 1000.0, m_follower.pose(), m_leader.pose());
        }
    }
}

wifibot::Reply SimRobots::reply() const
{
    const WifibotModel& model = m_follower.model();
    wifibot::Reply r;
    r.leftSpeed = std::int16_t(std::lround(model.ticksOfSpeed(m_follower.leftSpeedMps())));
    r.rightSpeed = std::int16_t(std::lround(model.ticksOfSpeed(m_follower.rightSpeedMps())));
    r.leftOdometry = m_follower.leftTicks();
    r.rightOdometry = m_follower.rightTicks();
    // 12.1 V when started, a tenth of a volt less every ten minutes, down to 10.5 V.
    const double minutes = m_startMs < 0 ? 0.0 : double(m_nowMs - m_startMs) / 60000.0;
    r.batteryDeciVolts
        = std::uint8_t(std::lround(std::clamp(121.0 - minutes / 10.0, 105.0, 121.0)));
    // The front IR sensors see the leader when it is close ahead.
    const Pose2D& f = m_follower.pose();
    const Pose2D& l = m_leader.pose();
    const double dx = l.x - f.x;
    const double dy = l.y - f.y;
    const double ahead = dx * std::cos(f.theta) + dy * std::sin(f.theta);
    const double side = -dx * std::sin(f.theta) + dy * std::cos(f.theta);
    if (ahead > 0 && ahead < 1.5 && std::fabs(side) < 0.4) {
        const auto ir
            = std::uint8_t(std::clamp(255.0 * 0.2 / std::max(0.2, ahead - 0.25), 0.0, 255.0));
        (side > 0 ? r.irFrontLeft : r.irFrontRight) = ir;
    }
    r.current = std::uint8_t(m_watchdogTripped ? 2 : 8);
    r.version = 0x54; // 'T': Tandem's simulated firmware
    return r;
}

} // namespace tandem
