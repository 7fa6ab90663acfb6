#include "sim/simsession.h"

#include <algorithm>

namespace tandem {

namespace {

std::vector<Pose2D> othersOf(const SimRobots& robots)
{
    std::vector<Pose2D> poses = robots.robotPoses();
    poses.erase(poses.begin());
    return poses;
}

} // namespace

SimSession::SimSession(Options options)
    : m_options(options)
    , m_robots(options.robots)
    , m_world(options.seed)
{
    m_robots.advance(0);
    m_history.push_back({0, m_robots.followerPose(), m_robots.leaderPose(), othersOf(m_robots)});
}

void SimSession::advance(std::int64_t ms)
{
    const std::int64_t end = m_nowMs + std::max<std::int64_t>(0, ms);
    while (m_nowMs < end) {
        m_nowMs = std::min(end, m_nowMs + 10);
        m_robots.advance(m_nowMs);
        m_history.push_back(
            {m_nowMs, m_robots.followerPose(), m_robots.leaderPose(), othersOf(m_robots)});
    }
    const std::int64_t keep = m_options.cameraDelayMs + 1000;
    while (m_history.size() > 2 && m_history[1].ms <= m_nowMs - keep) {
        m_history.pop_front();
    }
}

const SimSession::Sample& SimSession::sampleAt(std::int64_t ms) const
{
    // The newest sample not after ms; before the start, the first one.
    auto it = std::upper_bound(m_history.begin(), m_history.end(), ms,
        [](std::int64_t t, const Sample& s) { return t < s.ms; });
    return it == m_history.begin() ? m_history.front() : *std::prev(it);
}

std::pair<Pose2D, Pose2D> SimSession::posesAt(std::int64_t ms) const
{
    const Sample& s = sampleAt(ms);
    return {s.follower, s.leader};
}

std::vector<Pose2D> SimSession::robotsAt(std::int64_t ms) const
{
    const Sample& s = sampleAt(ms);
    std::vector<Pose2D> robots{s.leader};
    robots.insert(robots.end(), s.others.begin(), s.others.end());
    return robots;
}

SimFrame SimSession::cameraFrame(std::int64_t* captureMs)
{
    const std::int64_t capture = m_nowMs - m_options.cameraDelayMs;
    const Sample& s = sampleAt(capture);
    if (captureMs) {
        *captureMs = capture;
    }
    return m_world.renderRobots(s.follower, robotsAt(capture), m_frameIndex++);
}

} // namespace tandem
