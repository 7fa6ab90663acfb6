#include "training/trainingjob.h"

#include <chrono>
#include <iterator>

#include <QFile>
#include <QFileInfo>

#include "annotation/imglabdataset.h"
#include "training/samplegenerator.h"
#include "training/splitmix.h"

namespace tandem {

namespace {

// Whether @p file goes to the held-out part: a draw fixed by the seed and the file's name, so
// the split is the same on every run and on a resume, whatever the order of the images.
bool heldOut(const QString& file, std::uint32_t seed, double fraction)
{
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : file.toUtf8()) {
        h = (h ^ std::uint8_t(c)) * 1099511628211ull;
    }
    return SplitMix64(h ^ (std::uint64_t(seed) << 32)).uniform() < fraction;
}

// Splits @p path into the part trained on and the part kept out, both with absolute image
// paths, written beside @p out.
bool splitDataset(const QString& path, const TrainingJob& job, TrainingPlan* plan, QString* error)
{
    const std::optional<ImglabDataset> dataset = ImglabDataset::load(path, error);
    if (!dataset) {
        return false;
    }
    ImglabDataset train = *dataset;
    ImglabDataset held = *dataset;
    train.images.clear();
    held.images.clear();
    for (const ImglabImage& image : dataset->images) {
        ImglabImage absolute = image;
        absolute.file = ImglabDataset::resolve(path, image.file);
        (heldOut(image.file, job.trainer.seed, job.heldOutFraction) ? held : train)
            .images.push_back(std::move(absolute));
    }
    if (held.images.empty() || train.images.empty()) {
        *error = QStringLiteral("%1: %2 images are too few to keep %3 % of them out")
                     .arg(path)
                     .arg(dataset->images.size())
                     .arg(job.heldOutFraction * 100.0, 0, 'g', 3);
        return false;
    }
    train.comment = QStringLiteral("the part of %1 a cascade is trained on").arg(path);
    held.comment = QStringLiteral("the part of %1 kept out of training").arg(path);
    plan->trainDataset = job.out + QStringLiteral(".train.xml");
    plan->heldOutDataset = job.out + QStringLiteral(".heldout.xml");
    plan->heldOutImages = int(held.images.size());
    return train.save(plan->trainDataset, error) && held.save(plan->heldOutDataset, error);
}

} // namespace

QString trainingCheckpointPath(const QString& out)
{
    return out + QStringLiteral(".checkpoint.xml");
}

bool runTrainingJob(TrainingJob job, const std::function<void(const TrainingPlan&)>& planned,
    const std::function<void(const StageReport&)>& stage, TrainingOutcome* outcome, QString* error,
    const std::atomic<bool>* cancel)
{
    *outcome = {};
    const auto start = std::chrono::steady_clock::now();
    TrainerOptions& o = job.trainer;
    o.checkpointPath = trainingCheckpointPath(job.out);
    o.cancel = cancel;
    if (!job.resume) {
        QFile::remove(o.checkpointPath);
    }
    TrainingPlan plan;
    plan.trainDataset = job.dataset;
    if (!job.dataset.isEmpty() && job.heldOutFraction > 0
        && !splitDataset(job.dataset, job, &plan, error)) {
        return false;
    }

    // Positives, augmented up to what the stages will need.
    SampleGenerator samples(o.window, o.seed);
    const int sources = job.dataset.isEmpty()
        ? samples.addCrops(job.crops, error)
        : samples.addDataset(plan.trainDataset, job.labels, error);
    if (sources < 0) {
        return false;
    }
    if (sources == 0) {
        *error = QStringLiteral("no positives: no box of %1 matches and is at least %2x%3")
                     .arg(job.dataset.isEmpty() ? job.crops : job.dataset)
                     .arg(o.window.width)
                     .arg(o.window.height);
        return false;
    }
    // Stages drop up to 1 - minHitRate of the positives each; keep enough in reserve.
    const int needed = int(o.numPos * (1.0 + (1.0 - o.minHitRate) * o.numStages) + 0.5) + 10;
    QStringList backgroundPaths;
    for (const QString& path : job.backgrounds) {
        // The dataset itself as backgrounds: only its training part (nothing held out is seen).
        const bool same = !job.dataset.isEmpty()
            && QFileInfo(path).canonicalFilePath() == QFileInfo(job.dataset).canonicalFilePath();
        backgroundPaths << (same ? plan.trainDataset : path);
    }
    if (job.datasetNegatives && !job.dataset.isEmpty()) {
        backgroundPaths << plan.trainDataset;
    }
    if (backgroundPaths.isEmpty()) {
        *error = QStringLiteral("no backgrounds: name an image folder or a dataset whose images "
                                "have no box");
        return false;
    }
    std::vector<cv::Mat> backgrounds;
    for (const QString& path : backgroundPaths) {
        std::vector<cv::Mat> more = loadBackgrounds(path, error);
        if (more.empty()) {
            return false;
        }
        std::move(more.begin(), more.end(), std::back_inserter(backgrounds));
    }

    CascadeTrainer trainer(o);
    trainer.setPositives(samples.generate(needed));
    plan.positiveBoxes = sources;
    plan.samples = needed;
    plan.backgrounds = int(backgrounds.size());
    trainer.setBackgrounds(std::move(backgrounds));
    if (const QString problem = trainer.check(); !problem.isEmpty()) {
        *error = problem;
        return false;
    }
    outcome->plan = plan;
    if (planned) {
        planned(plan);
    }
    std::optional<TrainedCascade> cascade = trainer.train(stage, error);
    outcome->cancelled = trainer.cancelled();
    outcome->stopReason = trainer.stopReason();
    if (!cascade || !cascade->save(job.out, error)) {
        return false;
    }
    QFile::remove(o.checkpointPath);
    outcome->cascade = std::move(cascade);
    outcome->seconds
        = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return true;
}

} // namespace tandem
