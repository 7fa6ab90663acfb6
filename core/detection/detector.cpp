#include "detection/detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

namespace tandem {

const char* searchModeName(SearchMode mode)
{
    return mode == SearchMode::Tracking ? "tracking" : "full";
}

namespace {

cv::Mat toGrey(const cv::Mat& frame, bool equalize)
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

FrameDetection Detector::detect(const cv::Mat& frame)
{
    const auto start = std::chrono::steady_clock::now();
    FrameDetection result;
    const cv::Mat grey = toGrey(frame, m_search.equalizeHistogram);
    const cv::Rect whole(0, 0, grey.cols, grey.rows);

    result.mode = m_search.tracking ? m_mode : SearchMode::Full;
    result.frameSize = grey.size();
    if (result.mode == SearchMode::Tracking) {
        const double tol = m_search.trackingSizeTolerance;
        const cv::Size last = m_lastLocation.size();
        result.minSize = cv::Size(
            int(std::floor(last.width * (1.0 - tol))), int(std::floor(last.height * (1.0 - tol))));
        result.maxSize = cv::Size(
            int(std::ceil(last.width * (1.0 + tol))), int(std::ceil(last.height * (1.0 + tol))));
        // The user's own limits still hold while tracking.
        result.minSize.width = std::max(result.minSize.width, m_search.minSize.width);
        result.minSize.height = std::max(result.minSize.height, m_search.minSize.height);
        if (m_search.maxSize.area() > 0) {
            result.maxSize.width = std::min(result.maxSize.width, m_search.maxSize.width);
            result.maxSize.height = std::min(result.maxSize.height, m_search.maxSize.height);
        }
        // Grow the region by the margin, and at least enough to hold the largest window.
        const int mx = std::max(int(std::ceil(m_search.trackingMargin * last.width)),
            (result.maxSize.width - last.width + 1) / 2 + 1);
        const int my = std::max(int(std::ceil(m_search.trackingMargin * last.height)),
            (result.maxSize.height - last.height + 1) / 2 + 1);
        result.searchRegion = cv::Rect(m_lastLocation.x - mx, m_lastLocation.y - my,
                                  last.width + 2 * mx, last.height + 2 * my)
            & whole;
    } else {
        result.minSize = m_search.minSize;
        result.maxSize = m_search.maxSize;
        result.searchRegion = whole;
    }

    result.cascades = runCascades(grey, result.searchRegion, result.minSize, result.maxSize);
    result.decision = m_decider.decide(votesOf(result.cascades));
    markPartial(result.decision, result.frameSize);
    updateTracking(result.decision, grey.size());
    result.detectMs
        = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
    return result;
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
