#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include <QString>
#include <QStringList>

#include "detection/cascadebank.h"
#include "detection/detectorkind.h"
#include "detection/decision.h"
#include "detection/detectionresult.h"
#include "detection/searchoptions.h"
#include "detection/viewclass.h"

namespace tandem {

/**
 * @brief How one frame's single detection (or none) compares with its boxes.
 *
 * The rules, applied by matchFrame():
 * - the detection is a true positive when its best IoU with a box that is not `ignore` reaches
 *   the threshold; that box is found, every other non-ignored box of the frame is a false
 *   negative;
 * - otherwise, when it reaches the threshold on an `ignore` box it counts neither way
 *   (`onIgnored`), and otherwise it is a false positive;
 * - every non-ignored box the detection did not find is a false negative (an `ignore` box never
 *   is);
 * - a frame with no non-ignored box and no detection is a true negative.
 */
struct FrameOutcome
{
    int truePositives = 0;  ///< 0 or 1: a frame has one decided window
    int falsePositives = 0; ///< 0 or 1
    int falseNegatives = 0; ///< non-ignored boxes not found
    bool trueNegative = false;
    bool onIgnored = false; ///< the detection lay on an ignore box and counted neither way
    double iou = 0;         ///< the detection's best IoU with a non-ignored box (0 without)

    bool isMiss() const { return falseNegatives > 0; }
    bool isFalseAlarm() const { return falsePositives > 0; }
    bool isError() const { return isMiss() || isFalseAlarm(); }
};

/**
 * @brief Matches @p detection against a frame's boxes (see FrameOutcome for the rules).
 * @param boxes the frame's boxes that count
 * @param ignored its `ignore` boxes
 * @param minIou IoU (intersectionOverUnion()) a detection needs on a box, e.g. 0.5
 */
FrameOutcome matchFrame(const std::optional<cv::Rect>& detection,
    const std::vector<cv::Rect>& boxes, const std::vector<cv::Rect>& ignored, double minIou);

/**
 * @brief The outcome in one word, as the CSV writes it: `tn`, `tp`, `fp`, `fn`, `fp+fn`,
 *        `tp+fn` (a box found, another missed) or `ignored` (a detection on an ignore box, no
 *        other box).
 */
QString outcomeName(const FrameOutcome& outcome);

/**
 * @brief TP, FP, FN, TN summed over frames, with precision, recall and F-measure.
 *
 * \f$P = TP/(TP+FP)\f$, \f$R = TP/(TP+FN)\f$, \f$F = 2PR/(P+R)\f$ (the thesis's §4 metrics).
 * The 0/0 cases: no detection at all gives P = 1 (nothing was claimed wrongly), no box to find
 * gives R = 1 (nothing was missed), and P + R = 0 gives F = 0.
 */
struct DetectionCounts
{
    int frames = 0;
    int truePositives = 0;
    int falsePositives = 0;
    int falseNegatives = 0;
    int trueNegatives = 0;

    void add(const FrameOutcome& outcome);
    double precision() const;
    double recall() const;
    double fMeasure() const;
    bool operator==(const DetectionCounts&) const = default;
};

/** @brief One image of a dataset with its boxes split by the `ignore` flag. */
struct TruthFrame
{
    QString file; ///< as the dataset names it
    QString path; ///< resolved against the dataset's folder
    std::vector<cv::Rect> boxes;
    std::vector<cv::Rect> ignored;
};

/** @brief A dataset's score at one set of thresholds. */
struct DatasetScore
{
    DecisionOptions decision;
    DetectionCounts counts;
    /** Per cascade (bank order), each from its own representative when neighbours exceed
     *  min_neighbours; min_percentage does not apply to one cascade. */
    std::vector<DetectionCounts> perCascade;
    std::vector<Decision> decisions;    ///< per frame
    std::vector<FrameOutcome> outcomes; ///< per frame

    /** @brief Indices of the frames with a miss or a false alarm, in order. */
    std::vector<int> errorFrames() const;
    /** @brief The first frame after @p fromIndex with a miss or a false alarm, or -1 (no wrap:
     *         nextError(-1) is the first one). */
    int nextError(int fromIndex) const;
};

/** @brief One point of a threshold sweep. */
struct SweepPoint
{
    int minNeighbours = 0;
    double minPercentage = 0;
    DetectionCounts counts;
};

/** @brief How DatasetEvaluation::run() detects and matches. */
struct DatasetEvaluationOptions
{
    /** The search; `tracking` false searches every frame whole (re-decisions are exact). */
    SearchOptions search = [] {
        SearchOptions s;
        s.tracking = false;
        return s;
    }();
    DecisionOptions decision;
    double minIou = 0.5;
};

/**
 * @brief An imglab dataset against the pipeline the app runs: the `Detector` (bank, search,
 *        decision) over the images in dataset order, as one sequence, with every frame's
 *        FrameDetection kept.
 *
 * The decided window (`Decision::hit` and `location`) is the frame's detection, matched by
 * matchFrame(). The kept votes let new thresholds (min_neighbours, min_percentage, history
 * length) be decided again without a new detection: score() replays a `DecisionMaker` over the
 * sequence. With `search.tracking` false the search does not depend on the decisions, so the
 * replay equals a fresh run with those thresholds. With tracking on it does (the search area
 * follows the decided window), so a replay is only an approximation: isReplayExact() is false
 * and an exact sweep must run() again per threshold.
 */
class DatasetEvaluation
{
public:
    /** @brief progress(done, total) after each image. */
    using Progress = std::function<void(int, int)>;

    /**
     * @brief Holds detections made elsewhere (or by hand, in tests).
     * @param roles the bank's cascade roles, in bank order, as the decision weighs them
     */
    DatasetEvaluation(std::vector<TruthFrame> truth, std::vector<FrameDetection> detections,
        QStringList cascadeNames, std::vector<CascadeRole> roles, DatasetEvaluationOptions options);

    /**
     * @brief Loads the dataset at @p datasetPath and runs a `Detector` over its images.
     * @param kind the detector kind, e.g. the cascades (loaded; null or empty is an error)
     * @param error names the dataset (file:line:column) or the image that cannot be read;
     *        empty when cancelled
     * @param cancel when set (from any thread) the run stops after the current image
     * @return empty on an error or when cancelled
     */
    static std::optional<DatasetEvaluation> run(const QString& datasetPath,
        std::unique_ptr<DetectorKind> kind, const DatasetEvaluationOptions& options, QString* error,
        const Progress& progress = {}, const std::atomic<bool>* cancel = nullptr);
    /** @brief run() with a cascade bank (CascadeKind). */
    static std::optional<DatasetEvaluation> run(const QString& datasetPath, CascadeBank bank,
        const DatasetEvaluationOptions& options, QString* error, const Progress& progress = {},
        const std::atomic<bool>* cancel = nullptr);

    /** @brief The thresholds of the run, re-decided (equal to the run's own decisions). */
    DatasetScore score() const { return score(m_options.decision); }
    /** @brief The dataset scored with @p decision, re-decided from the kept votes. */
    DatasetScore score(const DecisionOptions& decision) const;
    /** @brief Replays a `DecisionMaker` with @p decision over the kept votes, frame by frame. */
    std::vector<Decision> redecide(const DecisionOptions& decision) const;

    /** @brief score() at every min_neighbours of [@p from, @p to], the rest from @p base. */
    std::vector<SweepPoint> sweepMinNeighbours(int from, int to, const DecisionOptions& base) const;
    /** @brief score() at each of @p percentages, the rest from @p base. */
    std::vector<SweepPoint> sweepMinPercentage(
        const std::vector<double>& percentages, const DecisionOptions& base) const;

    /** @brief Whether score() with other thresholds equals a fresh run (tracking off). */
    bool isReplayExact() const { return !m_options.search.tracking; }

    int frameCount() const { return int(m_truth.size()); }
    const std::vector<TruthFrame>& truth() const { return m_truth; }
    const std::vector<FrameDetection>& detections() const { return m_detections; }
    const QStringList& cascadeNames() const { return m_cascadeNames; }
    const DatasetEvaluationOptions& options() const { return m_options; }
    /** @brief The most neighbours any cascade had in any frame (a sweep's useful top). */
    int maxNeighbours() const;
    /** @brief Mean detection time per frame (FrameDetection::detectMs), ms. */
    double msPerFrame() const;

private:
    std::vector<CascadeVote> votesOf(const FrameDetection& frame) const;

    std::vector<TruthFrame> m_truth;
    std::vector<FrameDetection> m_detections;
    QStringList m_cascadeNames;
    std::vector<CascadeRole> m_roles;
    DatasetEvaluationOptions m_options;
};

/**
 * @brief The per-frame CSV of an evaluation at @p score's thresholds, one row per image:
 *        `index,image,boxes,ignored,hit,cascade,x,y,width,height,iou,outcome`.
 *
 * `image` is the file as the dataset names it; `boxes` and `ignored` count its boxes without and
 * with the ignore flag; `hit` is 0 or 1; `cascade` the selected cascade when a hit; `x..height`
 * the decided window and `iou` its best IoU with a counted box (all empty without a hit);
 * `outcome` is outcomeName().
 */
QString datasetEvaluationCsv(const DatasetEvaluation& evaluation, const DatasetScore& score);

} // namespace tandem
