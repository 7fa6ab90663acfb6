#pragma once

#include <array>
#include <optional>
#include <vector>

#include <QString>

#include "training/haarfeature.h"

namespace tandem {

/** @brief traincascade's feature types: Haar-like features or multi-block LBP codes. */
enum class FeatureType
{
    Haar,
    Lbp
};

QString featureTypeName(FeatureType type);
bool featureTypeFromName(const QString& name, FeatureType* type);

/**
 * @brief A weak classifier (OpenCV's stump). HAAR: value < threshold gives left, else right.
 *        LBP (categorical): code c gives left when bit c of subset is set, else right.
 */
struct WeakStump
{
    int feature = 0; ///< index into TrainedCascade::features or lbpFeatures
    float threshold = 0.f;
    std::array<int, 8> subset{}; ///< LBP: bit (c & 31) of subset[c >> 5] for code c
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
 * @brief A cascade being trained or trained: OpenCV traincascade's BOOST model with HAAR or
 *        LBP features.
 */
struct TrainedCascade
{
    cv::Size window{50, 22};
    FeatureType featureType = FeatureType::Haar;
    HaarMode mode = HaarMode::All; ///< HAAR only
    double minHitRate = 0.995;
    double maxFalseAlarm = 0.5;
    int maxWeakCount = 100;
    std::vector<HaarFeature> features;   ///< HAAR: the features the stages use
    std::vector<LbpFeature> lbpFeatures; ///< LBP: the features the stages use
    std::vector<TrainedStage> stages;

    /** @brief Index of @p f in features, appending it when new. */
    int addFeature(const HaarFeature& f);
    /** @brief Index of @p f in lbpFeatures, appending it when new. */
    int addFeature(const LbpFeature& f);

    /** @brief Weak classifier @p w's output on sample @p i. */
    float weakOutput(const WeakStump& w, const SampleSet& samples, int i) const;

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
