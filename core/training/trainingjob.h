#pragma once

#include <atomic>
#include <functional>
#include <optional>

#include <QString>
#include <QStringList>

#include "training/cascademodel.h"
#include "training/cascadetrainer.h"

namespace tandem {

/**
 * @brief Everything one cascade training takes: the positives (a dataset's boxes or a folder
 *        of crops), the backgrounds, the trainer's parameters and where the cascade goes.
 */
struct TrainingJob
{
    QString dataset;    ///< imglab dataset whose boxes are the positives
    QStringList labels; ///< which boxes; empty: every box not ignored, whatever its label
    QString crops;      ///< or a folder of positive crops (instead of dataset)
    /** Background folders or dataset.xml files (their images without boxes). */
    QStringList backgrounds;
    /** The dataset's own images without boxes are backgrounds too (its training part's). */
    bool datasetNegatives = false;
    /**
     * Share of the dataset's images (0 to 0.9) kept out of training, chosen by the seed before
     * anything is trained and the same on a resume: the cascade is measured on them after.
     */
    double heldOutFraction = 0.0;
    TrainerOptions trainer; ///< checkpointPath is OUT.checkpoint.xml
    QString out;            ///< the cascade XML
    bool resume = true;     ///< false: an old checkpoint is removed first
};

/** @brief What a job is about to train on (after the inputs were read). */
struct TrainingPlan
{
    int positiveBoxes = 0;  ///< boxes (or crops) the positives come from
    int samples = 0;        ///< positive windows generated (augmented) for the stages
    int backgrounds = 0;    ///< background images
    QString trainDataset;   ///< the dataset part trained on (the dataset itself without a split)
    QString heldOutDataset; ///< the part kept out, empty without a split
    int heldOutImages = 0;
};

/** @brief How a job ended. */
struct TrainingOutcome
{
    std::optional<TrainedCascade> cascade; ///< written to TrainingJob::out
    QString stopReason;                    ///< fewer stages than asked, and why
    bool cancelled = false;                ///< the checkpoint keeps the stages finished
    double seconds = 0;
    TrainingPlan plan;
};

/**
 * @brief The one training path of `tandem-cli train` and the window's Train Cascade dock:
 *        reads the positives and backgrounds, splits off the held-out part, trains (resuming
 *        from the checkpoint), writes the cascade and removes the checkpoint.
 * @param planned called once the inputs are read, before the first stage
 * @param stage called after each stage (on the calling thread)
 * @param cancel when set (from any thread) training stops at once, keeping the checkpoint
 * @return false with @p error on a problem with the inputs or a write, or when cancelled
 */
bool runTrainingJob(TrainingJob job, const std::function<void(const TrainingPlan&)>& planned,
    const std::function<void(const StageReport&)>& stage, TrainingOutcome* outcome, QString* error,
    const std::atomic<bool>* cancel = nullptr);

/** @brief The checkpoint of a job writing @p out: `OUT.checkpoint.xml`. */
QString trainingCheckpointPath(const QString& out);

} // namespace tandem
