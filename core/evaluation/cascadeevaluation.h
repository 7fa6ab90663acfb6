#pragma once

#include <vector>

#include <opencv2/core/types.hpp>

#include <QString>

namespace tandem {

/** @brief Intersection over union of two rectangles (0 when either is empty). */
double intersectionOverUnion(const cv::Rect& a, const cv::Rect& b);

/**
 * @brief How one frame's detections compare with its truth: each truth box is found by its
 *        best-overlapping detection when that IoU reaches the threshold; every detection that
 *        finds no truth box is a false positive.
 */
struct FrameMatch
{
    int truths = 0;
    int found = 0;
    int falsePositives = 0;
    std::vector<double> bestIou; ///< per truth box
};

FrameMatch matchDetections(
    const std::vector<cv::Rect>& truth, const std::vector<cv::Rect>& detections, double minIou);

/**
 * @brief A cascade on a rendered data set (images/, truth.csv), the way:
 *        `cv::CascadeClassifier::detectMultiScale(scaleFactor, minNeighbours)`, counting the
 *        fully visible leaders (box off the image border) within a distance range.
 */
struct CascadeEvaluationOptions
{
    double scaleFactor = 1.1;
    int minNeighbours = 3;
    double minIou = 0.5;
    double minDistanceCm = 100;
    double maxDistanceCm = 350;
    int maxFrames = -1; ///< only the first frames; -1 for all
};

struct CascadeEvaluation
{
    int frames = 0;
    int leaders = 0;        ///< fully visible leaders in the distance range
    int found = 0;          ///< of those, found at IoU >= minIou
    int overlapping = 0;    ///< of those, with any detection at IoU > 0.1
    double meanBestIou = 0; ///< over the overlapping ones
    int falsePositives = 0; ///< detections that found no leader, all frames
    int leaderFreeFrames = 0;
    int leaderFreeFalsePositives = 0;

    double foundPercent() const { return leaders ? 100.0 * found / leaders : 0.0; }
    double falsePositivesPerFrame() const { return frames ? double(falsePositives) / frames : 0.0; }
};

/**
 * @brief Runs @p cascadePath over the data set in @p dir.
 * @param error set to a message naming the file on failure
 */
bool evaluateCascade(const QString& cascadePath, const QString& dir,
    const CascadeEvaluationOptions& options, CascadeEvaluation* result, QString* error);

} // namespace tandem
