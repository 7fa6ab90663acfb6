#include "detection/detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "detection/autogain.h"
#include "detection/neighbours.h"

namespace tandem {

const char* searchModeName(SearchMode mode)
{
    return mode == SearchMode::Tracking ? "tracking" : "full";
}

namespace {

cv::Mat toGrey(const cv::Mat& frame, bool equalize, bool gain)
{
    cv::Mat grey;
    if (frame.channels() == 3) {
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    } else if (frame.channels() == 4) {
        cv::cvtColor(frame, grey, cv::COLOR_BGRA2GRAY);
    } else {
        grey = frame;
    }
    if (grey.depth() != CV_8U) {
        grey.convertTo(grey, CV_8U);
    }
    if (gain) {
        grey = autoGained(grey);
    }
    if (equalize) {
        cv::Mat eq;
        cv::equalizeHist(grey, eq);
        grey = eq;
    }
    return grey;
}

} // namespace

Detector::Detector(CascadeBank bank, SearchOptions search, DecisionOptions decision)
    : Detector(std::make_unique<CascadeKind>(std::move(bank)), search, decision)
{ }

Detector::Detector(
    std::unique_ptr<DetectorKind> kind, SearchOptions search, DecisionOptions decision)
    : m_kind(std::move(kind))
    , m_search(search)
    , m_decider(decision)
{ }

std::vector<CascadeDetection> Detector::runCascades(
    const cv::Mat& grey, const cv::Rect& region, cv::Size minSize, cv::Size maxSize)
{
    return m_kind->scan(grey, region, minSize, maxSize, m_search);
}

Detector::TrackingWindow Detector::trackingWindow(const cv::Rect& last, const cv::Rect& whole) const
{
    TrackingWindow w;
    const double tol = m_search.trackingSizeTolerance;
    const cv::Size size = last.size();
    w.minSize = cv::Size(
        int(std::floor(size.width * (1.0 - tol))), int(std::floor(size.height * (1.0 - tol))));
    w.maxSize = cv::Size(
        int(std::ceil(size.width * (1.0 + tol))), int(std::ceil(size.height * (1.0 + tol))));
    // The user's own limits still hold while tracking.
    w.minSize.width = std::max(w.minSize.width, m_search.minSize.width);
    w.minSize.height = std::max(w.minSize.height, m_search.minSize.height);
    if (m_search.maxSize.area() > 0) {
        w.maxSize.width = std::min(w.maxSize.width, m_search.maxSize.width);
        w.maxSize.height = std::min(w.maxSize.height, m_search.maxSize.height);
    }
    // Grow the region by the margin, and at least enough to hold the largest window.
    const int mx = std::max(int(std::ceil(m_search.trackingMargin * size.width)),
        (w.maxSize.width - size.width + 1) / 2 + 1);
    const int my = std::max(int(std::ceil(m_search.trackingMargin * size.height)),
        (w.maxSize.height - size.height + 1) / 2 + 1);
    w.region
        = cv::Rect(last.x - mx, last.y - my, size.width + 2 * mx, size.height + 2 * my) & whole;
    return w;
}

FrameDetection Detector::detect(const cv::Mat& frame)
{
    const auto start = std::chrono::steady_clock::now();
    FrameDetection result;
    const cv::Mat grey = toGrey(frame, m_search.equalizeHistogram, m_search.autoGain);
    const cv::Rect whole(0, 0, grey.cols, grey.rows);
    result.frameSize = grey.size();

    std::vector<TrackingWindow> windows;
    if (m_search.agents) {
        windows = agentWindows(whole);
        result.mode = windows.empty() ? SearchMode::Full : SearchMode::Tracking;
    } else {
        result.mode = m_search.tracking ? m_mode : SearchMode::Full;
        if (result.mode == SearchMode::Tracking) {
            windows.push_back(trackingWindow(m_lastLocation, whole));
        }
    }
    if (windows.empty()) {
        result.minSize = m_search.minSize;
        result.maxSize = m_search.maxSize;
        result.searchRegion = whole;
        result.cascades = runCascades(grey, result.searchRegion, result.minSize, result.maxSize);
    } else {
        // One region, or several searched each on its own: the result names their union.
        SearchRegion all = windows.front();
        for (size_t k = 1; k < windows.size(); ++k) {
            unite(all, windows[k]);
        }
        result.searchRegion = all.region;
        result.minSize = all.minSize;
        result.maxSize = all.maxSize;
        result.cascades = windows.size() == 1
            ? runCascades(grey, all.region, all.minSize, all.maxSize)
            : scanRegions(grey, windows);
    }
    if (m_search.agents && result.mode == SearchMode::Tracking) {
        for (const TrackingWindow& w : windows) {
            result.searchRegions.push_back(w.region);
        }
    }

    result.decision = m_decider.decide(votesOf(result.cascades));
    markPartial(result.decision, result.frameSize);
    updateTracking(result.decision, grey.size());
    if (m_search.agents) {
        decideAgents(result);
        updateAgentTracking(result);
    }
    result.detectMs
        = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
    return result;
}

std::vector<Detector::TrackingWindow> Detector::agentWindows(const cv::Rect& whole)
{
    std::vector<TrackingWindow> windows;
    if (!m_search.tracking || m_agents.empty()
        || m_framesSinceFull + 1 >= std::max(1, m_search.agentFullSearchEvery)) {
        m_framesSinceFull = 0;
        return windows;
    }
    for (const TrackedAgent& a : m_agents) {
        const TrackingWindow w = trackingWindow(a.location, whole);
        if (!w.region.empty()) {
            windows.push_back(w);
        }
    }
    if (m_search.agentNearWidth > 0) {
        TrackingWindow near;
        near.region = whole;
        near.minSize = cv::Size(
            std::max(m_search.minSize.width, int(std::ceil(m_search.agentNearWidth * whole.width))),
            m_search.minSize.height);
        near.maxSize = m_search.maxSize.area() > 0 ? m_search.maxSize : whole.size();
        if (near.minSize.width <= near.maxSize.width) {
            windows.push_back(near);
        }
    }
    // Overlapping regions are searched once, as their union with both size ranges.
    mergeOverlapping(windows);
    if (windows.empty()) {
        m_framesSinceFull = 0;
    } else {
        ++m_framesSinceFull;
    }
    return windows;
}

std::vector<CascadeDetection> Detector::scanRegions(
    const cv::Mat& grey, const std::vector<TrackingWindow>& windows)
{
    std::vector<CascadeDetection> merged;
    std::vector<std::vector<std::pair<cv::Rect, double>>> hits;
    std::vector<char> scoring; // per model: the kind scores its windows
    for (const TrackingWindow& w : windows) {
        const std::vector<CascadeDetection> part
            = runCascades(grey, w.region, w.minSize, w.maxSize);
        merged.resize(part.size());
        hits.resize(part.size());
        scoring.resize(part.size(), 0);
        for (size_t i = 0; i < part.size(); ++i) {
            for (size_t k = 0; k < part[i].rawHits.size(); ++k) {
                hits[i].emplace_back(
                    part[i].rawHits[k], k < part[i].scores.size() ? part[i].scores[k] : 0.0);
            }
            scoring[i] = scoring[i] || !part[i].scores.empty();
        }
    }
    // As one scan would give them: sorted, grouped.
    for (size_t i = 0; i < merged.size(); ++i) {
        std::sort(hits[i].begin(), hits[i].end(),
            [&](const auto& a, const auto& b) { return rectLess(a.first, b.first); });
        const bool scored = scoring[i] != 0;
        for (const auto& [rect, score] : hits[i]) {
            merged[i].rawHits.push_back(rect);
            if (scored) {
                merged[i].scores.push_back(score);
            }
        }
        const NeighbourGroup group = groupNeighbours(merged[i].rawHits, m_search.groupEps);
        merged[i].neighbours = group.neighbours;
        merged[i].representative = group.representative;
        if (scored && group.largestLabel >= 0) {
            for (size_t k = 0; k < merged[i].rawHits.size(); ++k) {
                if (group.labels[k] == group.largestLabel
                    && (!merged[i].score || merged[i].scores[k] > *merged[i].score)) {
                    merged[i].score = merged[i].scores[k];
                }
            }
        }
    }
    return merged;
}

void Detector::decideAgents(FrameDetection& result) const
{
    std::vector<std::vector<NeighbourCluster>> clusters;
    std::vector<CascadeRole> roles;
    for (size_t i = 0; i < result.cascades.size(); ++i) {
        clusters.push_back(groupNeighbours(result.cascades[i].rawHits, m_search.groupEps).clusters);
        roles.push_back(m_kind->info(int(i)).role);
    }
    result.agents = tandem::decideAgents(clusters, roles, m_decider.options().minNeighbours);
    const cv::Rect whole(0, 0, result.frameSize.width, result.frameSize.height);
    for (AgentDetection& a : result.agents) {
        a.partial = (a.location & whole) != a.location;
    }
}

void Detector::updateAgentTracking(const FrameDetection& result)
{
    const cv::Rect whole(0, 0, result.frameSize.width, result.frameSize.height);
    std::vector<TrackedAgent> next;
    for (const AgentDetection& a : result.agents) {
        if (!(a.location & whole).empty()) {
            next.push_back({a.location, 0});
        }
    }
    // An agent missed this frame is still searched for a few frames (framesToReacquire).
    for (const TrackedAgent& was : m_agents) {
        const bool found = std::any_of(next.begin(), next.end(),
            [&](const TrackedAgent& n) { return !(n.location & was.location).empty(); });
        if (!found && was.missed + 1 < m_search.framesToReacquire) {
            next.push_back({was.location, was.missed + 1});
        }
    }
    m_agents = std::move(next);
}

void Detector::markPartial(Decision& decision, const cv::Size& frameSize)
{
    const cv::Rect whole(0, 0, frameSize.width, frameSize.height);
    decision.partial = decision.hit && decision.location && frameSize.area() > 0
        && (*decision.location & whole) != *decision.location;
}

Decision Detector::redecide(const FrameDetection& frame) const
{
    Decision decision = m_decider.evaluate(votesOf(frame.cascades));
    markPartial(decision, frame.frameSize);
    return decision;
}

std::vector<CascadeVote> Detector::votesOf(const std::vector<CascadeDetection>& cascades) const
{
    std::vector<CascadeVote> votes;
    votes.reserve(cascades.size());
    for (size_t i = 0; i < cascades.size(); ++i) {
        votes.push_back(
            {cascades[i].neighbours, cascades[i].representative, m_kind->info(int(i)).role});
    }
    return votes;
}

void Detector::updateTracking(const Decision& decision, const cv::Size& frameSize)
{
    if (!m_search.tracking) {
        m_mode = SearchMode::Full;
        return;
    }
    if (decision.hit && decision.location) {
        // Unclipped: a window cut by the frame's edge keeps its size for the next search.
        m_lastLocation = *decision.location;
        m_framesWithoutHit = 0;
        m_mode = (m_lastLocation & cv::Rect(0, 0, frameSize.width, frameSize.height)).empty()
            ? SearchMode::Full
            : SearchMode::Tracking;
        return;
    }
    if (m_mode == SearchMode::Tracking && ++m_framesWithoutHit >= m_search.framesToReacquire) {
        m_mode = SearchMode::Full;
        m_framesWithoutHit = 0;
    }
}

void Detector::reset()
{
    m_decider.reset();
    m_mode = SearchMode::Full;
    m_framesWithoutHit = 0;
    m_lastLocation = {};
    m_agents.clear();
    m_framesSinceFull = 0;
}

void Detector::setSearchOptions(const SearchOptions& options)
{
    m_search = options;
    if (!m_search.tracking) {
        m_mode = SearchMode::Full;
    }
}

void Detector::setDecisionOptions(const DecisionOptions& options)
{
    m_decider.setOptions(options);
}

} // namespace tandem
