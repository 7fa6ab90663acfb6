#pragma once

#include <optional>
#include <vector>

#include <QString>

#include "training/haarfeature.h"

namespace tandem {

/** @brief A weak classifier: value < threshold gives left, else right (OpenCV's stump). */
struct WeakStump
{
    int feature = 0; ///< index into TrainedCascade::features
    float threshold = 0.f;
    float left = 0.f;
    float right = 0.f;
};

/** @brief A boosted stage: the window passes when the sum of its weaks is >= threshold. */
struct TrainedStage
{
    std::vector<WeakStump> weaks;
    float threshold = 0.f;
    double hitRate = 0.0;    ///< on the training positives
    double falseAlarm = 0.0; ///< on the training negatives
};

/**
 * @brief A cascade being trained or trained: OpenCV traincascade's BOOST/HAAR model.
 */
struct TrainedCascade
{
    cv::Size window{50, 22};
    HaarMode mode = HaarMode::All;
    double minHitRate = 0.995;
    double maxFalseAlarm = 0.5;
    int maxWeakCount = 100;
    std::vector<HaarFeature> features; ///< the features the stages use
    std::vector<TrainedStage> stages;

    /** @brief Index of @p f in features, appending it when new. */
    int addFeature(const HaarFeature& f);

    /** @brief Whether a sample passes stages [0, @p stageCount) in OpenCV's arithmetic. */
    bool accepts(const SampleSet& samples, int i, int stageCount = -1) const;
    /** @brief The sum of stage @p s on sample @p i. */
    double stageSum(const SampleSet& samples, int i, int s) const;

    /**
     * @brief Writes OpenCV's traincascade XML (through a temporary file renamed into place),
     *        loadable by cv::CascadeClassifier.
     */
    bool save(const QString& path, QString* error) const;

    /** @brief Reads a cascade written by save() (to resume a training). */
    static std::optional<TrainedCascade> load(const QString& path, QString* error);
};

} // namespace tandem
