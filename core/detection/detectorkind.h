#pragma once

#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <QString>
#include <QStringList>

#include "detection/cascadebank.h"
#include "detection/detectionresult.h"
#include "detection/searchoptions.h"
#include "detection/stumpcascade.h"

namespace tandem {

/** @brief A part of the frame to search and the window sizes to search it with. */
struct SearchRegion
{
    cv::Rect region;
    cv::Size minSize;
    cv::Size maxSize;
};

/** @brief The raw hits' fixed order: by top, left, width, height. */
bool rectLess(const cv::Rect& a, const cv::Rect& b);

/** @brief Grows @p into to hold @p other: the regions' union, both size ranges. */
void unite(SearchRegion& into, const SearchRegion& other);

/**
 * @brief Merges regions that overlap and whose size ranges meet into one, their union with both
 *        size ranges, until none do, so that no window is searched twice (a window has one
 *        size: regions of disjoint size ranges share none).
 */
void mergeOverlapping(std::vector<SearchRegion>& regions);

/** @brief One model of a detector kind: a cascade of the bank, or a BoW model. */
struct DetectorModelInfo
{
    QString name;        ///< e.g. `wifi_side`, or the BoW model's base name
    QString path;        ///< the file it was loaded from
    cv::Size windowSize; ///< the smallest window it scores
    CascadeRole role = CascadeRole::Other;
};

/**
 * @brief What finds candidate windows in a frame: a cascade bank, or the SIFT + Bag-of-Words +
 *        SVM detector.
 *
 * A kind only scans: for one region and one window-size range it gives, per model, the
 * candidate windows (with scores where the kind has them), their largest cluster and its
 * representative. The search strategy (full search to acquire, tracking around the last hit,
 * reacquisition) and the decision are Detector's, the same for every kind.
 */
class DetectorKind
{
public:
    virtual ~DetectorKind() = default;

    /** @brief `cascades` or `bow`, as `--detector` names it. */
    virtual QString kindName() const = 0;
    /** @brief Models scanned per frame (the bank's cascades; one BoW model). */
    virtual int size() const = 0;
    virtual DetectorModelInfo info(int index) const = 0;
    QStringList names() const;

    /**
     * @brief Scans @p region of @p grey for windows from @p minSize to @p maxSize (0x0: the
     *        model's own limits), one entry per model in order; rawHits in frame pixels,
     *        sorted, so the same frame gives the same result on every run.
     * @param grey 8-bit single-channel frame
     */
    virtual std::vector<CascadeDetection> scan(const cv::Mat& grey, const cv::Rect& region,
        cv::Size minSize, cv::Size maxSize, const SearchOptions& search)
        = 0;
};

/** @brief The cascade bank as a detector kind (OpenCV's or Tandem's evaluator per cascade). */
class CascadeKind final : public DetectorKind
{
public:
    explicit CascadeKind(CascadeBank bank);

    QString kindName() const override { return QStringLiteral("cascades"); }
    int size() const override { return m_bank.size(); }
    DetectorModelInfo info(int index) const override;
    std::vector<CascadeDetection> scan(const cv::Mat& grey, const cv::Rect& region,
        cv::Size minSize, cv::Size maxSize, const SearchOptions& search) override;

    const CascadeBank& bank() const { return m_bank; }

    /** @brief Where the gated search (SearchOptions::gatedBank) runs the other cascades. */
    using GateRegion = SearchRegion;
    /**
     * @brief The gated search's regions around the gate's @p rawHits: one per cluster, the
     *        windows' bounding box grown by SearchOptions::gateMargin of the largest and sizes
     *        within SearchOptions::gateSizeTolerance; overlapping ones merged; each clipped to
     *        @p within.
     */
    static std::vector<GateRegion> gateRegions(
        const std::vector<cv::Rect>& rawHits, const cv::Rect& within, const SearchOptions& search);
    /** @brief The bank's one All cascade when it has others too, else -1 (no gating). */
    int gateIndex() const;

private:
    CascadeBank m_bank;
    StumpPyramid m_pyramid; ///< the gated search's shared pyramid, its buffers kept
};

} // namespace tandem
