#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <QString>
#include <QStringList>

#include "training/splitmix.h"

namespace tandem {

/**
 * @brief Augmentation of positive samples, createsamples' job (paper Fig. 5).
 */
struct AugmentOptions
{
    double maxRotationDeg = 4.0;    ///< uniform in +-this
    double contrast = 0.25;         ///< gain uniform in [1 - c, 1 + c]
    double brightness = 25.0;       ///< offset uniform in +-this grey levels
    bool mirror = true;             ///< flip half the samples left-right (views symmetric in grey)
    double maxShiftFraction = 0.04; ///< crop jitter, fraction of the box size
};

/**
 * @brief Cuts training windows out of annotated images: a box's crop has the window's aspect,
 *        the box's width and its bottom (the wheels on the floor), so that the window's width is
 *        the robot's width, the quantity the distance model reads.
 */
class SampleGenerator
{
public:
    SampleGenerator(cv::Size window, std::uint32_t seed, AugmentOptions augment = {});

    /**
     * @brief Adds the boxes of an imglab dataset whose label is in @p labels (all boxes when
     *        @p labels is empty); ignored boxes are skipped.
     * @return how many boxes were added; -1 with @p error on a file problem
     */
    int addDataset(const QString& datasetXml, const QStringList& labels, QString* error);

    /** @brief Adds every image of @p dir as a whole sample (resized to the window). */
    int addCrops(const QString& dir, QString* error);

    int sourceCount() const { return int(m_sources.size()); }

    /**
     * @brief @p count windows, 8-bit grey, each one source (in turn) augmented anew; the first
     *        pass over the sources is unaugmented.
     */
    std::vector<cv::Mat> generate(int count);

private:
    struct Source
    {
        cv::Mat grey;  ///< the image
        cv::Rect crop; ///< the window-aspect crop, may reach outside the image
    };
    cv::Mat cut(const Source& s, bool augment);

    cv::Size m_window;
    SplitMix64 m_rng;
    AugmentOptions m_augment;
    std::vector<Source> m_sources;
};

/**
 * @brief Longest side a background image keeps: larger photographs (desktop wallpapers are
 *        2–6 K wide) are scaled down to it. A camera frame is 640×480; a 5 K photograph at full
 *        size gives mostly flat windows and costs fifty frames' scan per mining pass.
 */
inline constexpr int kMaxBackgroundSide = 1280;

/**
 * @brief Background images for negatives: a folder of images (photographs, video frames), or a
 *        dataset.xml whose images without boxes are taken (leader-free renders). Images whose
 *        longer side exceeds kMaxBackgroundSide are scaled down to it.
 * @return 8-bit grey images; empty with @p error on a problem
 */
std::vector<cv::Mat> loadBackgrounds(const QString& path, QString* error);

} // namespace tandem
