#pragma once

#include <functional>
#include <vector>

#include <opencv2/core/types.hpp>
#include <opencv2/objdetect.hpp>

#include <QString>
#include <QStringList>

#include "estimation/distancemodel.h"

namespace tandem {

/**
 * @brief Loads a cascade for `cv::CascadeClassifier`.
 * @param error set to a message naming @p path on failure
 */
bool loadCascadeFile(const QString& path, cv::CascadeClassifier* cascade, QString* error);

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
 *        `cv::CascadeClassifier::detectMultiScale(scaleFactor, minNeighbours)` against the
 *        leaders' window boxes, counting the leaders wholly in the image, not hidden by
 *        clutter and within a distance range.
 */
struct CascadeEvaluationOptions
{
    double scaleFactor = 1.1;
    int minNeighbours = 3;
    double minIou = 0.5;
    double minDistanceCm = 100;
    double maxDistanceCm = 350;
    int maxFrames = -1; ///< only the first frames; -1 for all
    /** Leaders with less of their body in view are neither counted nor false positives. */
    double minVisibleFraction = 0.9;
    /** Count only leaders of these view classes (truth.csv names); empty for all. */
    QStringList viewClasses;
    /** Each grey frame brightened first (autoGained(), SearchOptions::autoGain). */
    bool autoGain = false;
    /** Called as each frame of the data set is taken up: (frame, frames to read). */
    std::function<void(int, int)> progress;
};

/** @brief The counts of one light's frames (truth.csv's `light`), as the totals count. */
struct LightEvaluation
{
    QString light; ///< normal, dim, bright or backlit
    int frames = 0;
    int leaders = 0;
    int found = 0;
    int falsePositives = 0;

    double foundPercent() const { return leaders ? 100.0 * found / leaders : 0.0; }
    double falsePositivesPerFrame() const { return frames ? double(falsePositives) / frames : 0.0; }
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
    /** Per light of the data set, in lightConditionNames() order; empty for a data set
     *  rendered before truth.csv had a `light` column. */
    std::vector<LightEvaluation> byLight;

    double foundPercent() const { return leaders ? 100.0 * found / leaders : 0.0; }
    double falsePositivesPerFrame() const { return frames ? double(falsePositives) / frames : 0.0; }
};

/** @brief One row of a rendered data set's truth.csv, as the evaluations read it. */
struct TruthRow
{
    int line = 0; ///< in truth.csv
    QString imagePath;
    bool inScene = false;
    bool visible = false;
    double distanceCm = 0;
    double yawDeg = 0;
    double offsetCm = 0;
    QString viewClass;
    cv::Rect window; ///< the leader's window box when visible
    double visibleFraction = 0;
    QString light; ///< the frame's light (normal, dim, ...); empty in older data sets
    /** Which robot the row describes (truth.csv's `robot`; 0, the leader, in older data sets):
     *  a render of several robots has a row per robot per frame. */
    int robot = 0;
};

/**
 * @brief Reads `truth.csv` of the data set in @p dir.
 * @param error set to a message naming the file and line on failure
 */
bool readTruthTable(const QString& dir, std::vector<TruthRow>* rows, QString* error);

/**
 * @brief How well the oriented cascades tell a front/back view from a side view.
 *
 * For every counted leader of class fb_extreme or front_back (front/back) or side or
 * side_extreme (side), each group's score is the most neighbours (detectMultiScale's count)
 * that any of its two cascades gathers in a window on the leader (IoU >= minIou); the frame is
 * told right when the leader's own group scores higher. Diagonal leaders are left out.
 *
 * The yaw: for every counted leader an oriented cascade detects (diagonals too), the strongest
 * cascade's class and window, with the battery colours and wheel hubs in it (estimateYaw()),
 * against the true yaw.
 */
struct OrientationEvaluation
{
    int frames = 0;
    int leaders = 0; ///< counted front/back and side leaders
    int correct = 0;
    int undecided = 0; ///< neither group detected the leader
    int frontBackLeaders = 0;
    int frontBackCorrect = 0;
    int sideLeaders = 0;
    int sideCorrect = 0;
    int yawLeaders = 0;   ///< counted leaders an oriented cascade detected
    int yawEstimated = 0; ///< of those, with a valid yaw estimate (a colour seen)
    int yawWithin30 = 0;  ///< estimates within 30 degrees of the truth
    double medianYawErrorDeg = 0;

    double correctPercent() const { return leaders ? 100.0 * correct / leaders : 0.0; }
};

/**
 * @brief Runs the four oriented cascades of @p cascadeDir (wifi_front_back.xml,
 *        wifi_fb_extreme.xml, wifi_side.xml, wifi_side_extreme.xml) over the data set in @p dir.
 */
bool evaluateOrientation(const QString& cascadeDir, const QString& dir,
    const CascadeEvaluationOptions& options, OrientationEvaluation* result, QString* error);

/** @brief One leader for a calibration: its window, where it really was, its view class. */
struct CalibrationPair
{
    double widthPx = 0;
    double offsetPx = 0; ///< window centre minus image centre
    double distanceCm = 0;
    double offsetCm = 0;
    QString viewClass;
    double centreRowPx = 0; ///< the window centre's image row
};

/**
 * @brief Calibration pairs from the counted leaders of the data set in @p dir: the window of
 *        @p cascadePath's best detection on the leader (IoU >= minIou), or with an empty
 *        @p cascadePath the truth window box.
 */
bool collectCalibrationPairs(const QString& cascadePath, const QString& dir,
    const CascadeEvaluationOptions& options, std::vector<CalibrationPair>* pairs, QString* error);

/**
 * @brief Runs @p cascadePath over the data set in @p dir.
 * @param error set to a message naming the file on failure
 */
bool evaluateCascade(const QString& cascadePath, const QString& dir,
    const CascadeEvaluationOptions& options, CascadeEvaluation* result, QString* error);

} // namespace tandem
