#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <QString>

#include "training/lbpfeature.h"

namespace tandem {

/** @brief traincascade's feature sets: BASIC (upright), CORE (+ wide lines, centre-surround),
 *         ALL (+ the 45-degree tilted features of Lienhart and Maydt). */
enum class HaarMode
{
    Basic,
    Core,
    All
};

QString haarModeName(HaarMode mode);
bool haarModeFromName(const QString& name, HaarMode* mode);

/**
 * @brief A Haar-like feature: up to three weighted rectangles over the window (paper eq. 1),
 *        upright or tilted by 45 degrees; the first rectangle covers the whole feature.
 */
struct HaarFeature
{
    int count = 0;
    cv::Rect rect[3];
    float weight[3] = {0.f, 0.f, 0.f};
    bool tilted = false;
};

/**
 * @brief Every feature of @p mode that fits a window of @p window, in traincascade's order of
 *        kinds: edges (x2, y2), lines (x3, y3), CORE's wide lines (x4, y4), the diagonal
 *        (x2_y2), CORE's centre-surround, ALL's tilted edges and lines.
 */
std::vector<HaarFeature> generateHaarFeatures(cv::Size window, HaarMode mode);

/**
 * @brief Training samples as the detector sees them: each window's integral images and its
 *        variance normalisation, so that a feature's value here is bit for bit what
 *        cv::CascadeClassifier computes for the same window.
 */
class SampleSet
{
public:
    explicit SampleSet(cv::Size window = {50, 22});

    /** @brief Adds an 8-bit grey window of exactly the window size. */
    void add(const cv::Mat& window);
    void clear();

    int size() const { return int(m_invNorm.size()); }
    cv::Size windowSize() const { return m_window; }

    /**
     * @brief The feature's value on sample @p i: \f$(\sum_k w_k \cdot RecSum(r_k)) / \sigma\f$
     *        with \f$\sigma = \sqrt{A \cdot \sum I^2 - (\sum I)^2}\f$ over the window less a
     *        one-pixel border, in OpenCV's float arithmetic.
     */
    float value(const HaarFeature& feature, int i) const;

    /** @brief The LBP code (0..255) of @p feature on sample @p i, as LBPEvaluator computes it
     *         (no variance normalisation for LBP). */
    int lbpCode(const LbpFeature& feature, int i) const;

    /** @brief True when OpenCV would skip the window as flat (too little variance); HAAR
     *         only, OpenCV's LBP evaluator skips no window. */
    bool isFlat(int i) const { return m_flat[size_t(i)] != 0; }

private:
    cv::Size m_window;
    int m_stride = 0; // ints per sample plane, (w + 1) * (h + 1)
    std::vector<int> m_sums;
    std::vector<int> m_tilted;
    std::vector<float> m_invNorm;
    std::vector<unsigned char> m_flat;
};

} // namespace tandem
