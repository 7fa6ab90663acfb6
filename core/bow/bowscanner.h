#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "bow/bowmodel.h"
#include "bow/densesift.h"

namespace tandem {

/** @brief One window of a BoW scan with its SVM score. */
struct ScoredWindow
{
    cv::Rect box;     ///< the box the window reports (BowModel::boxInWindow): what is matched
    cv::Rect window;  ///< the window the SVM saw (may reach past the frame)
    double score = 0; ///< the SVM's signed decision value: larger is more leader
    int level = 0;    ///< which scale of the scan, from the smallest

    bool operator==(const ScoredWindow&) const = default;
};

/**
 * @brief Greedy non-maximum suppression (the thesis's future work): windows by falling score,
 *        each kept unless its box overlaps a kept one at IoU above @p maxIou.
 * @return the kept windows, best first
 */
std::vector<ScoredWindow> nonMaximumSuppression(std::vector<ScoredWindow> windows, double maxIou);

/**
 * @brief Box voting (Gidaris and Komodakis, 2015): each kept window's box becomes the mean of
 *        the boxes of @p windows that overlap it at IoU above @p minIou, itself among them,
 *        weighted by how far their score exceeds @p threshold; its window follows the box.
 *
 * The scan's windows sit a quarter window apart and its scales √2 apart, so the best single
 * window may miss a leader's box by half a step; the windows around it place the box between.
 */
void voteBoxes(std::vector<ScoredWindow>& kept, const std::vector<ScoredWindow>& windows,
    double minIou, double threshold, const BowModel& model);

/**
 * @brief The scales a scan of @p model searches: grids of cells over the frame area whose
 *        windows' boxes lie in @p region (see BowScanner::scan() for the arguments). The trainer
 *        reads its negatives from the same grids.
 */
std::vector<BowLevel> scanLevels(const BowModel& model, cv::Size frameSize, const cv::Rect& region,
    cv::Size minSize, cv::Size maxSize);

/**
 * @brief The grid of windows @p width frame pixels wide whose boxes lie in @p region, aligned
 *        to the region's top-left corner (one of scanLevels()'); empty when none fits.
 */
std::optional<BowLevel> regionLevel(const BowModel& model, const cv::Rect& region, double width);

/** @brief A grid of exactly one window, @p window (frame pixels): a training sample's. */
BowLevel windowLevel(const BowModel& model, const cv::Rect2d& window);

/**
 * @brief Scores sliding windows with a BowModel: dense SIFT once per scale, one word per
 *        descriptor, and each window's score read from its cells.
 *
 * Per scale, the frame area the windows need is resized so that a cell is
 * `geometry.cell` pixels and one SIFT descriptor is computed at every cell centre
 * (denseSiftDescriptors()); each is assigned its nearest visual word once (assignWords()).
 * Overlapping windows share their cells, so a window costs only its cells' look-ups: the SVM is
 * linear and the histogram is a sum over cells, so \f$w^\top h\f$ is the sum of per-cell
 * weights (the weight of the cell's word at level 0 plus in its quadrant). score() on a
 * windowHistogram() equals the scan's score for the same window (test_bow checks it).
 *
 * scan() is const and keeps no state between frames: any search strategy (full search,
 * tracking around the last hit) calls it with the region and sizes it wants.
 */
class BowScanner
{
public:
    explicit BowScanner(BowModel model);

    const BowModel& model() const { return m_model; }
    /** @brief The score a window must exceed to be a detection (the window's slider). */
    void setScoreThreshold(double threshold) { m_model.scoreThreshold = threshold; }

    /**
     * @brief Every window whose box lies in @p region, at scales whose box sizes lie in
     *        [@p minSize, @p maxSize], with its score.
     * @param grey 8-bit single-channel frame
     * @param region part of the frame the boxes must lie in (clipped to it; empty: the frame)
     * @param minSize smallest box (0x0: the model's smallest window)
     * @param maxSize largest box (0x0: as large as the frame)
     */
    std::vector<ScoredWindow> scan(const cv::Mat& grey, const cv::Rect& region = {},
        cv::Size minSize = {}, cv::Size maxSize = {}) const;

    /** @brief scan()'s windows whose score exceeds the model's threshold, in scan order. */
    std::vector<ScoredWindow> scanAbove(const cv::Mat& grey, const cv::Rect& region = {},
        cv::Size minSize = {}, cv::Size maxSize = {}) const;

    /** @brief What search() found: the windows above the threshold, and the detections. */
    struct Search
    {
        std::vector<ScoredWindow> above;   ///< the scan's and the refinement's, above the threshold
        std::vector<ScoredWindow> kept;    ///< non-maximum suppressed and voted, best first
        std::vector<ScoredWindow> unvoted; ///< kept's windows before the vote
    };

    /**
     * @brief scanAbove(), refined, non-maximum suppressed (model's nmsIou), the boxes voted
     *        (voteBoxes()).
     *
     * The refinement: the scan's scales lie scaleFactor apart (√2), so a leader can be a
     * quarter-step in scale from every window; its best window then misses its box and the
     * windows around do not agree. The best `refineWindows` windows after suppression are
     * scanned again (refineLevels()) at three scales √scaleFactor apart around their box, over
     * the box widened by a quarter of its width and heightened by its height each side, on a
     * grid aligned to that region rather than to the frame; windows above the threshold join
     * the scan's before the suppression and the vote.
     * @param grey 8-bit single-channel frame
     */
    Search search(const cv::Mat& grey, const cv::Rect& region = {}, cv::Size minSize = {},
        cv::Size maxSize = {}) const;

    /**
     * @brief search()'s detections, best first.
     * @param frame 8-bit BGR or grey
     */
    std::vector<ScoredWindow> detect(const cv::Mat& frame, const cv::Rect& region = {},
        cv::Size minSize = {}, cv::Size maxSize = {}) const;

    /**
     * @brief The levels search() scans again around @p box: three scales √scaleFactor apart
     *        centred on the box's, within [@p minSize, @p maxSize] and @p region (empty: the
     *        frame).
     */
    std::vector<BowLevel> refineLevels(const cv::Rect& box, cv::Size frameSize,
        const cv::Rect& region, cv::Size minSize, cv::Size maxSize) const;

    /** @brief The word grid of one level (denseSiftDescriptors(), then assignWords()). */
    cv::Mat words(const cv::Mat& grey, const BowLevel& level) const;

    /**
     * @brief The score of the window at cell (@p row, @p col) of a word grid, from its cells'
     *        weights: what scan() reports, equal to score(windowHistogram(...)).
     */
    double windowScore(const cv::Mat& words, int row, int col) const;

    /** @brief The score of a feature (windowHistogram()): the SVM's decision, leader positive. */
    double score(const cv::Mat& feature) const;

private:
    /** The windows of @p windows whose score exceeds the threshold, appended to @p out. */
    void appendAbove(
        const std::vector<ScoredWindow>& windows, std::vector<ScoredWindow>& out) const;
    /** Every window of @p levels with its score; `level` counts from @p firstLevel. */
    void scoreLevels(const cv::Mat& grey, const std::vector<BowLevel>& levels, int firstLevel,
        std::vector<ScoredWindow>& out) const;

    BowModel m_model;
    /** Per window cell (row-major) and word k: the SVM's weights of the entries the cell
     *  feeds with k (BowGeometry::cellOffsets()), summed and scaled by -alpha / cells. */
    std::vector<float> m_cellWeights;
    double m_bias = 0;
};

} // namespace tandem
