#include "sim/kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem {

DiffDrive::DiffDrive(WifibotModel model, Pose2D start)
    : m_model(model)
    , m_pose(start)
{ }

void DiffDrive::setEncoderNoise(double ticksPerStep, std::uint32_t seed)
{
    m_noiseTicks = ticksPerStep;
    m_rng.seed(seed);
}

void DiffDrive::step(double leftMps, double rightMps, double dtS)
{
    const double limit = m_model.speedOfTicks(m_model.maxSpeedTicks);
    m_leftMps = std::clamp(leftMps, -limit, limit);
    m_rightMps = std::clamp(rightMps, -limit, limit);
    const double v = 0.5 * (m_leftMps + m_rightMps);
    const double w = (m_rightMps - m_leftMps) / m_model.trackM;
    // Exact integration along the arc; a straight line when the turn rate vanishes.
    if (std::fabs(w) < 1e-9) {
        m_pose.x += v * dtS * std::cos(m_pose.theta);
        m_pose.y += v * dtS * std::sin(m_pose.theta);
    } else {
        const double theta1 = m_pose.theta + w * dtS;
        m_pose.x += v / w * (std::sin(theta1) - std::sin(m_pose.theta));
        m_pose.y -= v / w * (std::cos(theta1) - std::cos(m_pose.theta));
        m_pose.theta = theta1;
    }
    m_pose.theta = std::remainder(m_pose.theta, 2.0 * std::numbers::pi);

    double noiseL = 0.0;
    double noiseR = 0.0;
    if (m_noiseTicks > 0.0) {
        std::normal_distribution<double> noise(0.0, m_noiseTicks);
        noiseL = noise(m_rng);
        noiseR = noise(m_rng);
    }
    m_leftTicks += m_leftMps * dtS * m_model.ticksPerMetre + noiseL;
    m_rightTicks += m_rightMps * dtS * m_model.ticksPerMetre + noiseR;
}

std::int32_t DiffDrive::leftTicks() const
{
    return std::int32_t(std::llround(m_leftTicks));
}

std::int32_t DiffDrive::rightTicks() const
{
    return std::int32_t(std::llround(m_rightTicks));
}

QString trajectoryName(TrajectoryKind kind)
{
    return trajectoryNames().at(int(kind));
}

QStringList trajectoryNames()
{
    return {QStringLiteral("circle"), QStringLiteral("line"), QStringLiteral("figure8"),
        QStringLiteral("stopgo"), QStringLiteral("random")};
}

bool trajectoryFromName(const QString& name, TrajectoryKind* kind)
{
    const qsizetype i = trajectoryNames().indexOf(name);
    if (i < 0) {
        return false;
    }
    *kind = TrajectoryKind(i);
    return true;
}

LeaderTrajectory::LeaderTrajectory(TrajectoryKind kind, std::uint32_t seed)
    : m_kind(kind)
    , m_seed(seed)
{ }

LeaderTrajectory::Command LeaderTrajectory::at(double tS) const
{
    constexpr double pi = std::numbers::pi;
    switch (m_kind) {
    case TrajectoryKind::Circle:
        return {0.2, 0.2 / 0.5};
    case TrajectoryKind::Line:
        return {0.2, 0.0};
    case TrajectoryKind::Figure8: {
        const double loopS = 2.0 * pi * 0.6 / 0.2;
        const bool first = std::fmod(tS, 2.0 * loopS) < loopS;
        return {0.2, (first ? 1.0 : -1.0) * 0.2 / 0.6};
    }
    case TrajectoryKind::StopGo:
        return {std::fmod(tS, 6.0) < 4.0 ? 0.25 : 0.0, 0.0};
    case TrajectoryKind::Random: {
        // Piecewise-constant segments; each one's length and command come from the seed and
        // the segment's index, so any time can be asked for in any order. Segments are drawn
        // once and kept: a long run does not redraw them all at every step.
        while (m_segments.empty() || m_segments.back().endS <= tS) {
            const auto segment = std::uint32_t(m_segments.size());
            std::mt19937 rng(m_seed * 7919u + segment);
            std::uniform_real_distribution<double> length(1.0, 3.0);
            std::uniform_real_distribution<double> speed(0.0, 0.3);
            std::uniform_real_distribution<double> turn(-0.6, 0.6);
            const double start = m_segments.empty() ? 0.0 : m_segments.back().endS;
            const double end = start + length(rng);
            const double v = speed(rng);
            m_segments.push_back({end, {v, turn(rng)}});
        }
        const auto it = std::upper_bound(m_segments.begin(), m_segments.end(), tS,
            [](double t, const Segment& s) { return t < s.endS; });
        return it->command;
    }
    }
    return {};
}

std::pair<double, double> LeaderTrajectory::wheelSpeeds(const Command& c, double trackM)
{
    const double half = 0.5 * c.turnRadPerS * trackM;
    return {c.speedMps - half, c.speedMps + half};
}

} // namespace tandem
