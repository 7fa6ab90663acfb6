#pragma once

#include <functional>
#include <optional>

#include <QString>

#include "bow/bowmodel.h"
#include "bow/densesift.h"

namespace tandem {

/**
 * @brief How BowTrainer trains. The vocabulary's k-means and the SVM's C are the thesis's
 *        (BOWKMeansTrainer: 100 iterations, eps 0.001, one attempt, k-means++; C = 120).
 */
struct BowTrainingOptions
{
    int dictionarySize = 200;        ///< K, the visual words
    double c = 120;                  ///< the SVM's C
    BowGeometry geometry;            ///< window, cells, patch, step, pyramid levels
    double scaleFactor = 1.41421356; ///< between the scan's scales
    /** A negative window's box has IoU below this with every box of its image (ignored too). */
    double negativeIou = 0.3;
    int negativesPerImage = 20;     ///< random negative windows drawn from each image's scan
    int hardNegativeRounds = 2;     ///< retrain with the best-scoring false windows this often
    int hardNegativesPerImage = 10; ///< at most, per image and round
    int positiveJitters = 2;        ///< extra positives per box, shifted and scaled as a scan would
    bool mirror = true;             ///< each positive mirrored too (left-right)
    int vocabularyDescriptors = 20000; ///< descriptors the k-means clusters, at most
    unsigned seed = 1;                 ///< same seed, same model
};

/**
 * @brief Trains a BowModel from an imglab dataset.
 *
 * - Positives: every box without `ignore`, its window (BowModel::windowForBox(): the window
 *   that reports the box) and jittered copies, mirrored.
 * - Negatives: windows of the scan's own grids (scanLevels() over each whole image) whose box
 *   has IoU below negativeIou with every box (images without boxes give only negatives); then
 *   hardNegativeRounds rounds of the best-scoring such windows (hard negatives).
 * - The vocabulary: BOWKMeansTrainer on descriptors of positive and negative windows alike.
 * - Every sample's feature is windowHistogram() on its word grid: the scanner's own histogram.
 */
class BowTrainer
{
public:
    /** @brief progress(phase, done, total), e.g. ("descriptors", 12, 300). */
    using Progress = std::function<void(const QString& phase, int done, int total)>;

    /**
     * @brief Trains a model on the dataset at @p datasetPath.
     * @param error names the dataset or the image: unreadable, no positives, no negatives, an
     *        image smaller than the window
     * @return empty on an error
     */
    static std::optional<BowModel> train(const QString& datasetPath,
        const BowTrainingOptions& options, QString* error, const Progress& progress = {});
};

} // namespace tandem
