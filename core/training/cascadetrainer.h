#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <QString>

#include "training/cascademodel.h"
#include "training/splitmix.h"

namespace tandem {

/**
 * @brief traincascade's parameters, with its names and defaults where they mean the same.
 */
struct TrainerOptions
{
    cv::Size window{50, 22};                     ///< -w, -h
    FeatureType featureType = FeatureType::Haar; ///< --feature-type
    HaarMode mode = HaarMode::All;               ///< --mode (HAAR only)
    int numPos = 2000;                           ///< --num-pos: positives per stage
    int numNeg = 4000;                           ///< --num-neg: negatives per stage
    int numStages = 20;                          ///< --num-stages
    double minHitRate = 0.995;                   ///< --min-hit-rate, per stage
    double maxFalseAlarmRate = 0.5;              ///< --max-false-alarm-rate, per stage
    int maxWeakCount = 100;                      ///< --max-weak-count, per stage
    /**
     * Features tried per boosting round, drawn at random from the whole pool (a 50x22 ALL pool
     * holds about a million Haar features, the LBP pool about 31 000): each round looks at a
     * fresh sample, so over a stage's rounds the search still reaches across the pool, at a few
     * percent of the cost.
     */
    int featuresPerRound = 2000;
    std::uint32_t seed = 1;
    /** Where the stages so far are kept after each stage; empty: no resuming. */
    QString checkpointPath;
    /**
     * Set (from any thread) to stop at once: train() returns nothing with cancelled() true;
     * the checkpoint keeps the stages finished before.
     */
    const std::atomic<bool>* cancel = nullptr;
};

/** @brief What a finished stage reports (stdout and the GUI). */
struct StageReport
{
    int stage = 0;
    int weakCount = 0;
    double hitRate = 0.0;
    double falseAlarm = 0.0;
    /** Share of the windows scanned for this stage's negatives that the cascade so far let
     *  through: the cascade's false-alarm rate before this stage. */
    double negativeAcceptance = 1.0;
    double elapsedS = 0.0;
    bool resumed = false;
};

/**
 * @brief Trains a stump-based Gentle AdaBoost cascade of Haar or LBP features, as
 *        opencv_traincascade did.
 *
 * A Haar stump splits a feature's value at a threshold. An LBP stump is categorical: it splits
 * the 256 codes into two sets, the best of which for Gentle AdaBoost's squared error is found
 * exactly by ordering the codes by their weighted mean label and cutting that order once
 * (Breiman's result for two classes); codes no sample shows go to the lower, rejecting side.
 *
 * Each stage trains on positives the cascade so far still accepts and on negatives mined
 * from the backgrounds: at stage 0 random windows at random scales, later the windows the
 * cascade so far wrongly accepts (hard negatives), found by running it over the backgrounds.
 * A stage adds weak classifiers until its false-alarm rate is at most maxFalseAlarmRate with
 * its threshold set for minHitRate of the positives.
 */
class CascadeTrainer
{
public:
    explicit CascadeTrainer(TrainerOptions options);

    /** @brief Positive windows, 8-bit grey, exactly the window size. */
    void setPositives(std::vector<cv::Mat> windows);
    /** @brief Background images (8-bit grey) without the object. */
    void setBackgrounds(std::vector<cv::Mat> images);

    /**
     * @brief Refuses bad inputs before any work: no positives, windows of the wrong size, too
     *        few or too small backgrounds.
     * @return empty when the inputs are fine, else the reason
     */
    QString check() const;

    /**
     * @brief Trains; resumes from checkpointPath when it holds stages of the same parameters.
     * @param progress called after each stage
     * @param error set when training cannot go on
     * @return the cascade, possibly with fewer stages than asked when the backgrounds ran out
     *         of windows the cascade accepts (its false-alarm rate is then below what they show)
     */
    std::optional<TrainedCascade> train(
        const std::function<void(const StageReport&)>& progress, QString* error);

    /** @brief Why the last train() stopped before numStages, empty if it did not. */
    const QString& stopReason() const { return m_stopReason; }
    /** @brief The last train() was stopped by TrainerOptions::cancel. */
    bool cancelled() const { return m_cancelled; }

private:
    bool mineNegatives(
        const TrainedCascade& cascade, SampleSet& out, double* acceptance, QString* error);
    TrainedStage trainStage(TrainedCascade& cascade, const SampleSet& pos, const SampleSet& neg);

    TrainerOptions m_options;
    std::vector<cv::Mat> m_positives;
    std::vector<cv::Mat> m_backgrounds;
    /** Whether OpenCV's evaluator would look at this one-sample set's window at all. */
    bool usable(const SampleSet& one) const;

    std::vector<HaarFeature> m_pool;
    std::vector<LbpFeature> m_lbpPool;
    SplitMix64 m_rng;
    QString m_stopReason;
    bool m_cancelled = false;
    bool cancelRequested() const { return m_options.cancel && m_options.cancel->load(); }
};

} // namespace tandem
