#pragma once

#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <opencv2/ml.hpp>

#include <QString>

#include "bow/densesift.h"

namespace tandem {

/**
 * @brief A trained SIFT + Bag-of-Words + SVM detector (the NAO thesis, BRIEF §4): the visual
 *        vocabulary, the window geometry, the linear SVM and how the scanner searches.
 *
 * Saved as OpenCV FileStorage YAML (`tandem-cli train-bow --out MODEL.yml`); the README lists
 * the fields. A window's score is the SVM's signed decision value, larger for the leader:
 * \f$s(h) = -(\alpha\, w^\top h - \rho)\f$ for OpenCV's compressed linear SVM (OpenCV's raw
 * output is positive for the lower class label, -1, the background).
 */
struct BowModel
{
    BowGeometry geometry;
    cv::Mat vocabulary;       ///< K × 128 CV_32F: the k-means centres of SIFT descriptors
    cv::Ptr<cv::ml::SVM> svm; ///< C_SVC, LINEAR, trained on windowHistogram() features
    /**
     * The box a window reports, as fractions (x, y, width, height) of the window: the training
     * boxes' median aspect, centred (the leader's box, not the square around it).
     */
    cv::Rect2d boxInWindow{0, 0, 1, 1};
    /** Smallest window searched, frame pixels (its width): the training set's smallest leaders. */
    double minWindowPx = 48;
    /** Largest window searched, frame pixels (its width): the largest leaders; 0: no limit. */
    double maxWindowPx = 0;
    /** Window growth from one scale to the next (a full search spreads its scales evenly). */
    double scaleFactor = 1.41421356;
    /** A window is a detection when its score exceeds this (0: the SVM's own boundary). */
    double scoreThreshold = 0;
    /** Non-maximum suppression: a window overlapping a better one at IoU above this goes. */
    double nmsIou = 0.3;
    /**
     * The best this many windows of the scan are searched again around their box at scales
     * √scaleFactor apart (BowScanner::search()'s refinement); 0: no refinement (models written
     * before the field existed).
     */
    int refineWindows = 1;

    // What it was trained with (informative; the scanner does not read them).
    double c = 120;    ///< the SVM's C
    int positives = 0; ///< training windows
    int negatives = 0; ///< training windows
    unsigned seed = 1; ///< the trainer's seed
    QString dataset;   ///< the dataset file it was trained on

    int vocabularySize() const { return vocabulary.rows; }
    int featureLength() const { return geometry.featureLength(vocabularySize()); }
    /** @brief The window (frame rectangle) whose reported box is @p box. */
    cv::Rect2d windowForBox(const cv::Rect2d& box) const;
    /** @brief The box window @p window reports. */
    cv::Rect2d boxForWindow(const cv::Rect2d& window) const;

    /**
     * @brief Writes the model through a temporary file renamed into place (never half a file).
     * @param error "<file>: <problem>" on failure
     */
    bool save(const QString& path, QString* error) const;
    /**
     * @brief Reads a model, refusing a file that is not one, is truncated, or whose fields do
     *        not fit together.
     * @param error "<file>: <problem>", the problem naming the field
     */
    static std::optional<BowModel> load(const QString& path, QString* error);
};

} // namespace tandem
