#pragma once

#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "detection/cascadebank.h"
#include "detection/decision.h"
#include "detection/detectionresult.h"
#include "detection/detectorkind.h"
#include "detection/searchoptions.h"

namespace tandem {

/**
 * @brief Runs a detector kind (a cascade bank, or the BoW detector) on a sequence of frames:
 *        full search to acquire, then tracking.
 *
 * Each frame: BGR to grey (histogram equalisation optional), the kind's scan over the search
 * region (for cascades every cascade's `detectMultiScale` with `minNeighbors = 0` and neighbour
 * grouping), the decision. After a hit the next frames search only window sizes within
 * ±`trackingSizeTolerance` of the decided location and only a region around it; after
 * `framesToReacquire` frames without a hit the full search resumes (paper §3.3). While
 * tracking, windows may reach past the frame's edge by SearchOptions::edgeReach of their size
 * (the frame padded with its edge pixels), so a leader cut by the edge stays tracked; such a
 * decided window is marked Decision::partial.
 *
 * The cascades of a frame run concurrently; their raw hits are sorted, so the result is the same
 * as running them one by one. detect() is not re-entrant: one thread at a time.
 */
class Detector
{
public:
    /** @brief A cascade bank's detector (CascadeKind). */
    Detector(CascadeBank bank, SearchOptions search = {}, DecisionOptions decision = {});
    /** @brief Any kind's detector: the same search strategy and decision around its scan. */
    Detector(std::unique_ptr<DetectorKind> kind, SearchOptions search = {},
        DecisionOptions decision = {});

    /** @brief Detects in the next frame of the sequence (8-bit BGR or grey). */
    FrameDetection detect(const cv::Mat& frame);

    /**
     * @brief Runs the kind's models (the cascades) on one region with one size range, no
     *        tracking, no decision.
     * @param grey 8-bit single-channel frame
     * @param region part of @p grey to search (clipped to it)
     */
    std::vector<CascadeDetection> runCascades(
        const cv::Mat& grey, const cv::Rect& region, cv::Size minSize, cv::Size maxSize);

    /** @brief Recomputes the decision of a frame from its cascades' output, not recorded. */
    Decision redecide(const FrameDetection& frame) const;

    /** @brief Sets Decision::partial: a hit whose window is not wholly inside @p frameSize. */
    static void markPartial(Decision& decision, const cv::Size& frameSize);

    /** @brief Back to full search with an empty history. */
    void reset();

    void setSearchOptions(const SearchOptions& options);
    void setDecisionOptions(const DecisionOptions& options);
    const SearchOptions& searchOptions() const { return m_search; }
    const DecisionOptions& decisionOptions() const { return m_decider.options(); }

    /** @brief What scans the frames: the cascade bank or another kind. */
    const DetectorKind& kind() const { return *m_kind; }
    /** @brief The models' names in order (the cascades' base names). */
    QStringList names() const { return m_kind->names(); }
    SearchMode mode() const { return m_mode; }

private:
    /** Where tracking searches around @p last: the region and the window sizes. */
    using TrackingWindow = SearchRegion;
    TrackingWindow trackingWindow(const cv::Rect& last, const cv::Rect& whole) const;
    std::vector<CascadeVote> votesOf(const std::vector<CascadeDetection>& cascades) const;
    void updateTracking(const Decision& decision, const cv::Size& frameSize);
    /** With agents: the regions to search this frame (empty: the whole frame). */
    std::vector<TrackingWindow> agentWindows(const cv::Rect& whole);
    /** With agents: the scan of several regions as one (raw hits merged and regrouped). */
    std::vector<CascadeDetection> scanRegions(
        const cv::Mat& grey, const std::vector<TrackingWindow>& windows);
    void decideAgents(FrameDetection& result) const;
    void updateAgentTracking(const FrameDetection& result);

    std::unique_ptr<DetectorKind> m_kind;
    SearchOptions m_search;
    DecisionMaker m_decider;

    SearchMode m_mode = SearchMode::Full;
    cv::Rect m_lastLocation;
    int m_framesWithoutHit = 0;

    /** An agent tracking searches around, and the frames it has been missed in. */
    struct TrackedAgent
    {
        cv::Rect location;
        int missed = 0;
    };
    std::vector<TrackedAgent> m_agents;
    int m_framesSinceFull = 0;
};

} // namespace tandem
