#include "sim/simsession.h"

#include <algorithm>

namespace tandem {

SimSession::SimSession(Options options)
    : m_options(options)
    , m_robots(options.robots)
    , m_world(options.seed)
{
    m_robots.advance(0);
    m_history.push_back({0, m_robots.followerPose(), m_robots.leaderPose()});
}

void SimSession::advance(std::int64_t ms)
{
    const std::int64_t end = m_nowMs + std::max<std::int64_t>(0, ms);
    while (m_nowMs < end) {
        m_nowMs = std::min(end, m_nowMs + 10);
        m_robots.advance(m_nowMs);
        m_history.push_back({m_nowMs, m_robots.followerPose(), m_robots.leaderPose()});
    }
    const std::int64_t keep = m_options.cameraDelayMs + 1000;
    while (m_history.size() > 2 && m_history[1].ms <= m_nowMs - keep) {
        m_history.pop_front();
    }
}

std::pair<Pose2D, Pose2D> SimSession::posesAt(std::int64_t ms) const
{
    // The newest sample not after ms; before the start, the first one.
    auto it = std::upper_bound(m_history.begin(), m_history.end(), ms,
        [](std::int64_t t, const Sample& s) { return t < s.ms; });
    const Sample& s = it == m_history.begin() ? m_history.front() : *std::prev(it);
    return {s.follower, s.leader};
}

SimFrame SimSession::cameraFrame(std::int64_t* captureMs)
{
    const std::int64_t capture = m_nowMs - m_options.cameraDelayMs;
    const auto [follower, leader] = posesAt(capture);
    if (captureMs) {
        *captureMs = capture;
    }
    return m_world.renderPoses(follower, &leader, m_frameIndex++);
}

} // namespace tandem
