#include "control/agenttracker.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "estimation/hungarian.h"
#include "evaluation/cascadeevaluation.h"

namespace tandem {

AgentTracker::AgentTracker(AgentTrackerOptions options)
    : m_options(std::move(options))
{ }

void AgentTracker::reset()
{
    m_agents.clear();
    m_filters.clear();
    m_nextId = 0;
}

const TrackedAgent* AgentTracker::find(int id) const
{
    for (const TrackedAgent& a : m_agents) {
        if (a.id == id && id >= 0) {
            return &a;
        }
    }
    return nullptr;
}

AgentTracker::Filters AgentTracker::makeFilters() const
{
    // The follow loop's tuning, at the frame rate and in image time (no camera delay: a frame
    // is predicted to the next frame).
    EkfTuning distance = FollowOptions::defaultTuning();
    distance.periodS = m_options.framePeriodS;
    distance.delaySteps = 0;
    EkfTuning offset = FollowOptions::defaultOffsetTuning();
    offset.periodS = m_options.framePeriodS;
    offset.delaySteps = 0;
    const DistanceCalibration& c = m_options.calibration;
    Filters f{DistanceEkf(c.profile, distance),
        OffsetEkf(c.profile, offset, 1.0 / FollowOptions{}.trackCm, c.robotWidthCm)};
    if (m_options.useRow && c.row.valid()) {
        f.distance.setRowProfile(c.row, m_options.rowVariancePx2);
    }
    return f;
}

namespace {

/** @brief An agent's estimates and their spread from its filters. */
void setEstimates(TrackedAgent& agent, const DistanceEkf& distance, const OffsetEkf& offset)
{
    if (distance.initialised()) {
        agent.distanceCm = distance.distanceCm();
        agent.distanceSdCm = std::sqrt(std::max(0.0, distance.filter().estimateCovariance()(0, 0)));
    }
    if (offset.initialised()) {
        agent.offsetCm = offset.offsetCm();
        agent.offsetSdCm = std::sqrt(std::max(0.0, offset.filter().estimateCovariance()(0, 0)));
    }
}

} // namespace

cv::Rect AgentTracker::predictBox(const TrackedAgent& agent, const Filters& predicted) const
{
    if (!agent.ranged || !predicted.distance.initialised()) {
        return agent.box;
    }
    const DistanceCalibration& c = m_options.calibration;
    // The last window scaled by the filter's predicted change of distance; but a last window
    // that ranged nothing (on part of the robot, or cut by the frame's edge) is not the robot's
    // size: then the size the filter's distance gives.
    const double nowPx = c.profile.widthPx(std::max(1.0, predicted.distance.distanceCm()));
    const double lastPx = agent.lastRanged ? c.profile.widthPx(std::max(1.0, agent.distanceCm))
                                           : c.standardWidth(agent.box.width, agent.viewClass);
    const double scale = lastPx > 0 ? nowPx / lastPx : 1.0;
    const double width = agent.box.width * scale;
    const double height = agent.box.height * scale;
    double centreX = agent.box.x + agent.box.width / 2.0;
    if (predicted.offset.initialised()) {
        centreX = m_frameCentreX + predicted.offset.offsetCm() * nowPx / c.robotWidthCm;
    }
    const double centreY = agent.box.y + agent.box.height / 2.0;
    return {int(std::lround(centreX - width / 2)), int(std::lround(centreY - height / 2)),
        int(std::lround(width)), int(std::lround(height))};
}

const std::vector<TrackedAgent>& AgentTracker::update(const cv::Mat& image,
    const std::vector<AgentDetection>& detections, double leftCmS, double rightCmS)
{
    m_frameCentreX = image.cols / 2.0;
    const double mean = 0.5 * (leftCmS + rightCmS);
    const double difference = rightCmS - leftCmS;
    const DistanceCalibration& c = m_options.calibration;

    // Every agent's filters one frame ahead, without a measurement.
    std::vector<Filters> predicted = m_filters;
    for (size_t i = 0; i < m_agents.size(); ++i) {
        Filters& f = predicted[i];
        f.distance.step(mean, std::nullopt);
        if (f.distance.initialised()) {
            f.offset.step(difference, f.distance.distanceCm(),
                f.distance.measurementTimeDistanceCm(), std::nullopt);
        }
        m_agents[i].predictedBox = predictBox(m_agents[i], f);
    }

    // The assignment of least total 1 - IoU; pairs that hardly overlap are not pairs.
    Eigen::MatrixXd cost(Eigen::Index(m_agents.size()), Eigen::Index(detections.size()));
    for (size_t i = 0; i < m_agents.size(); ++i) {
        for (size_t j = 0; j < detections.size(); ++j) {
            const cv::Rect& p = m_agents[i].predictedBox;
            const cv::Rect& d = detections[j].location;
            const double ratio
                = double(std::max(p.width, d.width)) / std::max(1, std::min(p.width, d.width));
            cost(Eigen::Index(i), Eigen::Index(j))
                = ratio > m_options.maxSizeRatio ? 1.0 : 1.0 - intersectionOverUnion(p, d);
        }
    }
    std::vector<int> assigned = hungarianAssignment(cost);
    std::vector<bool> taken(detections.size(), false);
    for (size_t i = 0; i < assigned.size(); ++i) {
        if (assigned[i] >= 0 && 1.0 - cost(Eigen::Index(i), assigned[i]) < m_options.minIou) {
            assigned[i] = -1;
        }
        if (assigned[i] >= 0) {
            taken[size_t(assigned[i])] = true;
        }
    }

    // A detection's update of an agent and its filters.
    const auto observe = [&](TrackedAgent& agent, Filters& f, const AgentDetection& d) {
        const FollowMeasurement m = measureAgent(image, d);
        // A window on part of the robot (its width and row ranges disagree) or cut by the
        // frame's edge ranges for no filter, as in the follow loop.
        const RangedMeasurement r
            = rangeMeasurement(c, m, m_options.useRow, m_options.maxRangeRatio);
        const bool ranges = r.ranges();
        agent.lastRanged = ranges;
        f.distance.step(mean, ranges ? std::optional<double>(r.standard.widthPx) : std::nullopt,
            ranges ? r.standard.centreRowPx : std::nullopt);
        if (f.distance.initialised()) {
            f.offset.step(difference, f.distance.distanceCm(),
                f.distance.measurementTimeDistanceCm(), m.offsetPx);
        }
        agent.box = d.location;
        agent.seen = true;
        agent.missed = 0;
        ++agent.hits;
        agent.viewClass = d.viewClass;
        agent.yawDeg = m.yawDeg;
        agent.measurement = m;
        if (!m.partial) {
            agent.rawDistanceCm = r.widthDistanceCm;
        }
        agent.ranged = f.distance.initialised();
        setEstimates(agent, f.distance, f.offset);
    };

    std::vector<TrackedAgent> agents;
    std::vector<Filters> filters;
    for (size_t i = 0; i < m_agents.size(); ++i) {
        TrackedAgent agent = m_agents[i];
        if (assigned[i] >= 0) {
            Filters f = m_filters[i];
            observe(agent, f, detections[size_t(assigned[i])]);
            filters.push_back(f);
        } else {
            agent.seen = false;
            ++agent.missed;
            // A tentative agent missed is dropped; a confirmed one after dropAfterFrames.
            if (agent.id < 0 || agent.missed >= m_options.dropAfterFrames) {
                continue;
            }
            setEstimates(agent, predicted[i].distance, predicted[i].offset);
            filters.push_back(predicted[i]);
        }
        agents.push_back(agent);
    }
    for (size_t j = 0; j < detections.size(); ++j) {
        if (taken[j]) {
            continue;
        }
        TrackedAgent agent;
        agent.predictedBox = detections[j].location;
        Filters f = makeFilters();
        observe(agent, f, detections[j]);
        agents.push_back(agent);
        filters.push_back(f);
    }
    for (TrackedAgent& a : agents) {
        if (a.id < 0 && a.hits >= m_options.confirmFrames) {
            a.id = m_nextId++;
        }
    }
    // Confirmed agents by identity, then the tentative ones.
    std::vector<size_t> order(agents.size());
    for (size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        const int ia = agents[a].id < 0 ? 1 << 30 : agents[a].id;
        const int ib = agents[b].id < 0 ? 1 << 30 : agents[b].id;
        return ia < ib;
    });
    m_agents.clear();
    m_filters.clear();
    for (size_t i : order) {
        m_agents.push_back(agents[i]);
        m_filters.push_back(filters[i]);
    }
    return m_agents;
}

} // namespace tandem
