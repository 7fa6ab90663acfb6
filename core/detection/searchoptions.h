#pragma once

#include <optional>
#include <string_view>

#include <opencv2/core/types.hpp>

namespace tandem {

/**
 * @brief How the cascades search a frame (paper §3.3). Every default is the paper's or OpenCV's.
 */
struct SearchOptions
{
    /** Window growth per scale step; the paper shrinks by 0.95, i.e. grows by 1/0.95. */
    double scaleFactor = 1.0 / 0.95;
    /** Smallest window searched; 0x0 means the cascade's training window. */
    cv::Size minSize{};
    /** Largest window searched; 0x0 means as large as the frame allows. */
    cv::Size maxSize{};
    /** Equalise the grey frame's histogram before detection (off in the paper). */
    bool equalizeHistogram = false;
    /** Brighten a dark grey frame by one gain first (autoGained(); off in the paper). */
    bool autoGain = false;
    /** Relative tolerance of the neighbour rule (`cv::groupRectangles`' eps). */
    double groupEps = 0.2;

    /** After a hit, search only around it (tracking mode); false: full search every frame. */
    bool tracking = true;
    /** Tracking searches window sizes within this fraction of the last representative. */
    double trackingSizeTolerance = 0.2;
    /** Tracking region: the last representative grown on each side by this many of its sizes. */
    double trackingMargin = 0.5;
    /** Frames without a hit after which tracking gives up and full search resumes. */
    int framesToReacquire = 5;

    /** Run the cascades of a frame concurrently (results are identical either way). */
    bool concurrent = true;
    /**
     * Evaluate stump-based Haar cascades with Tandem's row-vectorised evaluator instead of
     * `cv::CascadeClassifier` (same raw hits, faster); other cascades always use OpenCV.
     */
    bool ownEvaluator = true;
    /**
     * In the gated search, build each region's pyramid once for all the other cascades (same
     * raw hits as one pyramid each, which false gives).
     */
    bool sharedPyramid = true;
    /**
     * The score a window must exceed, for a kind that scores its windows (the BoW detector's
     * SVM threshold, the window's slider); empty: the model's own. Cascades ignore it.
     */
    std::optional<double> scoreThreshold;

    /**
     * Gated bank search: the bank's Wifi_All (role All) searches the region alone and the other
     * cascades search only around each cluster of its raw hits (the cluster's windows grown by
     * gateMargin, sizes within gateSizeTolerance). Changes the raw hits of the other cascades,
     * so it is an option (measured in the README, "Search speed"); banks without exactly one
     * All cascade search every cascade.
     */
    bool gatedBank = true;
    /** Gate region: a cluster's bounding box grown on each side by this many of its largest
     *  window's sizes (1.0 kept the fresh-render recall of every cascade searching, 0.5 not). */
    double gateMargin = 1.0;
    /** Gate region's window sizes: the cluster's, widened by this fraction either way (0.2
     *  found the same oriented leaders on the fresh renders as 0.5 in about a quarter less
     *  time: README, "Tests and benchmarks"). */
    double gateSizeTolerance = 0.2;
    /**
     * Windows may reach past the frame's edge by up to this share of their width (height)
     * while tracking: the grey frame is padded by replicating its edge pixels, so a leader cut
     * by the edge stays tracked; its decided window is then marked partial. 0: windows stay
     * inside the frame.
     */
    double edgeReach = 0.5;

    /**
     * Several agents (robots) per frame, beyond the paper: FrameDetection::agents holds every
     * robot found (decideAgents()), and tracking searches around each of them, with a full
     * search every agentFullSearchEvery frames to acquire new ones. The single decision is
     * still made, from the same cascades' output. false: one leader, as the paper.
     */
    bool agents = false;
    /** With agents, while tracking: a full search every this many frames (1: every frame). */
    int agentFullSearchEvery = 10;
    /**
     * With agents, while tracking: the whole frame is also searched, every frame, for windows
     * at least this share of the frame's width. A near robot crosses the view in about a
     * second, between two full searches; its large windows are the cheap end of the pyramid.
     * 0: only the full searches acquire.
     */
    double agentNearWidth = 0.0;

    bool operator==(const SearchOptions&) const = default;
};

/**
 * @brief Which of the recent frames count for the selected cascade's share (paper §3.3: "the
 *        percentage of its hits in the last ten frames").
 */
enum class HistoryCount
{
    /** Frames in which it was the candidate: selected, with more than minNeighbours. Two
     *  cascades taking turns as the platform turns (Wifi_All and Side, say) then share the
     *  history, and neither may reach the percentage although both detect in every frame. */
    Selected,
    /** Frames in which it detected (more than minNeighbours), selected or not: the cascade
     *  taking over as the platform turns has been detecting all along. */
    Detected,
};

/** @brief HistoryCount's name in files and on the command line: "selected" or "detected". */
inline const char* historyCountName(HistoryCount count)
{
    return count == HistoryCount::Selected ? "selected" : "detected";
}

/** @brief The HistoryCount named @p name (historyCountName()), nullopt for any other word. */
inline std::optional<HistoryCount> historyCountNamed(std::string_view name)
{
    for (const HistoryCount c : {HistoryCount::Selected, HistoryCount::Detected}) {
        if (name == historyCountName(c)) {
            return c;
        }
    }
    return std::nullopt;
}

/**
 * @brief When a frame's selected cascade counts as a hit (paper §3.3).
 */
struct DecisionOptions
{
    /** A cascade detects when its neighbour count is strictly greater than this. */
    int minNeighbours = 3;
    /** Percentage (0-100) of the recent frames that must count for the selected cascade. */
    double minPercentage = 50.0;
    /** How many recent frames the percentage looks at (the paper: ten). */
    int historyLength = 10;
    /** Which of them count (sessions recorded before this option: Selected). */
    HistoryCount historyCount = HistoryCount::Detected;

    bool operator==(const DecisionOptions&) const = default;
};

} // namespace tandem
