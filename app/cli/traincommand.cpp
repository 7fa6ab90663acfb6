#include "traincommand.h"

#include <QCommandLineParser>

#include "cliutil.h"
#include "progressbar.h"
#include "detection/viewclass.h"
#include "sim/datasetrenderer.h"
#include "training/cascadetrainer.h"
#include "training/trainingjob.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli train (--data DATASET.xml [--role ROLE | --labels L,...] | --crops DIR)\n"
      "                        --bg DIR|DATASET.xml [--bg ...] --out CASCADE.xml\n"
      "                        [--num-pos N] [--num-neg N] [--num-stages N] [--min-hit-rate R]\n"
      "                        [--max-false-alarm-rate R] [--mode BASIC|CORE|ALL] [-w W] [-h H]\n"
      "                        [--feature-type HAAR|LBP] [--max-weak-count N]\n"
      "                        [--features-per-round N] [--seed S] [--held-out F] [--no-resume]\n";

} // namespace

int runTrain(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("data"),
            QStringLiteral("imglab dataset.xml whose boxes are the positives."),
            QStringLiteral("DATASET")},
        {QStringLiteral("role"),
            QStringLiteral("Which boxes: all (every box not ignored, whatever its label; the "
                           "default), or the view-class labels of front_back, side, fb_extreme, "
                           "side_extreme."),
            QStringLiteral("ROLE")},
        {QStringLiteral("labels"), QStringLiteral("Which boxes: a comma-separated label list."),
            QStringLiteral("L,...")},
        {QStringLiteral("crops"), QStringLiteral("A folder of positive crops instead of --data."),
            QStringLiteral("DIR")},
        {QStringLiteral("bg"),
            QStringLiteral("Backgrounds: a folder of images, or a dataset.xml (its images without "
                           "boxes); may be given more than once."),
            QStringLiteral("PATH")},
        {QStringLiteral("out"), QStringLiteral("The cascade XML to write."),
            QStringLiteral("FILE")},
        {QStringLiteral("num-pos"), QStringLiteral("Positives per stage (default 2000)."),
            QStringLiteral("N")},
        {QStringLiteral("num-neg"), QStringLiteral("Negatives per stage (default 4000)."),
            QStringLiteral("N")},
        {QStringLiteral("num-stages"), QStringLiteral("Stages (default 20)."), QStringLiteral("N")},
        {QStringLiteral("min-hit-rate"), QStringLiteral("Per stage (default 0.995)."),
            QStringLiteral("R")},
        {QStringLiteral("max-false-alarm-rate"), QStringLiteral("Per stage (default 0.5)."),
            QStringLiteral("R")},
        {QStringLiteral("mode"), QStringLiteral("BASIC, CORE or ALL (default ALL: tilted too)."),
            QStringLiteral("MODE")},
        {QStringLiteral("w"), QStringLiteral("Window width (default 50)."), QStringLiteral("W")},
        {QStringLiteral("h"), QStringLiteral("Window height (default 22)."), QStringLiteral("H")},
        {QStringLiteral("feature-type"),
            QStringLiteral("HAAR (default) or LBP (multi-block LBP; --mode does not apply)."),
            QStringLiteral("TYPE")},
        {QStringLiteral("max-weak-count"),
            QStringLiteral("Weak classifiers per stage at most "
                           "(default 100)."),
            QStringLiteral("N")},
        {QStringLiteral("features-per-round"),
            QStringLiteral("Features drawn from the pool per boosting round (default 2000)."),
            QStringLiteral("N")},
        {QStringLiteral("seed"), QStringLiteral("Seed (default 1)."), QStringLiteral("S")},
        {QStringLiteral("held-out"),
            QStringLiteral("Keep this share (0-0.9) of --data's images out of training, written "
                           "to OUT.heldout.xml to measure the cascade on (default 0)."),
            QStringLiteral("F")},
        {QStringLiteral("no-resume"),
            QStringLiteral("Start afresh even when OUT.checkpoint.xml holds earlier stages.")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    if (const auto done = parseCommandLine(parser, arguments, "train", usage)) {
        return *done;
    }
    OptionReader read(parser);
    TrainerOptions o;
    // The feature pool grows with the fourth power of the window: keep it to a few million.
    o.window.width = read.integer(QStringLiteral("w"), 50, 4, 64);
    o.window.height = read.integer(QStringLiteral("h"), 22, 4, 64);
    o.numPos = read.integer(QStringLiteral("num-pos"), o.numPos, 10, 1000000);
    o.numNeg = read.integer(QStringLiteral("num-neg"), o.numNeg, 1, 1000000);
    o.numStages = read.integer(QStringLiteral("num-stages"), o.numStages, 1, 100);
    o.minHitRate = read.number(QStringLiteral("min-hit-rate"), o.minHitRate, 0.5, 1.0);
    o.maxFalseAlarmRate
        = read.number(QStringLiteral("max-false-alarm-rate"), o.maxFalseAlarmRate, 0.01, 0.99);
    o.maxWeakCount = read.integer(QStringLiteral("max-weak-count"), o.maxWeakCount, 1, 10000);
    o.featuresPerRound
        = read.integer(QStringLiteral("features-per-round"), o.featuresPerRound, 1, 10000000);
    o.seed = std::uint32_t(read.number(QStringLiteral("seed"), 1, 0, 4294967295.0));
    const double heldOutFraction = read.number(QStringLiteral("held-out"), 0.0, 0.0, 0.9);
    const QString mode = read.choice(QStringLiteral("mode"), QStringLiteral("ALL"),
        {QStringLiteral("BASIC"), QStringLiteral("CORE"), QStringLiteral("ALL")});
    const QString featureType = read.choice(QStringLiteral("feature-type"), QStringLiteral("HAAR"),
        {QStringLiteral("HAAR"), QStringLiteral("LBP")});
    const QString role = read.choice(QStringLiteral("role"), QStringLiteral("all"),
        {QStringLiteral("all"), QStringLiteral("front_back"), QStringLiteral("side"),
            QStringLiteral("fb_extreme"), QStringLiteral("side_extreme")});
    if (!read.ok()) {
        err() << "tandem-cli train: " << read.error() << "\n";
        return ExitUsage;
    }
    if (o.window.area() > 2500) {
        err() << "tandem-cli train: -w " << o.window.width << " -h " << o.window.height
              << ": the window may cover at most 2500 pixels (50x50)\n";
        return ExitUsage;
    }
    haarModeFromName(mode, &o.mode);
    featureTypeFromName(featureType, &o.featureType);
    if (o.featureType == FeatureType::Lbp && parser.isSet(QStringLiteral("mode"))) {
        err() << "tandem-cli train: --mode applies to HAAR features only, not to "
                 "--feature-type LBP\n";
        return ExitUsage;
    }
    const QString outFile = parser.value(QStringLiteral("out"));
    const QString bg = parser.value(QStringLiteral("bg"));
    const QString data = parser.value(QStringLiteral("data"));
    const QString crops = parser.value(QStringLiteral("crops"));
    if (outFile.isEmpty() || bg.isEmpty() || (data.isEmpty() == crops.isEmpty())) {
        err() << "tandem-cli train: --out, --bg and one of --data or --crops are required\n"
              << usage;
        return ExitUsage;
    }

    TrainingJob job;
    job.dataset = data;
    job.crops = crops;
    job.out = outFile;
    job.backgrounds = parser.values(QStringLiteral("bg"));
    job.resume = !parser.isSet(QStringLiteral("no-resume"));
    job.heldOutFraction = heldOutFraction;
    // --role all takes the dataset whole, whatever its labels (a user's own, `person`,
    // `robot_a`, or the renders' view classes); the others pick view-class labels.
    if (parser.isSet(QStringLiteral("labels"))) {
        job.labels
            = parser.value(QStringLiteral("labels")).split(QLatin1Char(','), Qt::SkipEmptyParts);
    } else if (!data.isEmpty() && role != QLatin1String("all")) {
        job.labels = datasetLabelsForRole(cascadeRoleFromName(QStringLiteral("wifi_") + role));
    }
    job.trainer = o;

    // The stages' lines go to stdout as they are; on a terminal a bar on stderr counts them.
    ProgressBar bar(QStringLiteral("train"));
    const auto planned = [&](const TrainingPlan& plan) {
        out() << "training " << outFile << ": " << plan.positiveBoxes << " positive boxes, "
              << plan.samples << " samples, window " << o.window.width << "x" << o.window.height
              << ", "
              << (o.featureType == FeatureType::Lbp ? QStringLiteral("LBP features")
                                                    : QStringLiteral("HAAR mode ") + mode)
              << "\n";
        if (!plan.heldOutDataset.isEmpty()) {
            out() << "held out " << plan.heldOutImages << " images: " << plan.heldOutDataset
                  << " (trained on " << plan.trainDataset << ")\n";
        }
        out().flush();
        bar.update(0, o.numStages);
    };
    const auto stage = [&bar, &o](const StageReport& r) {
        bar.finish(); // the stage's line below the bar, the bar again after it
        if (r.resumed) {
            // The checkpoint keeps the stages, not the figures they were trained with.
            out() << QStringLiteral("stage %1: %2 weak, resumed from the checkpoint")
                         .arg(r.stage)
                         .arg(r.weakCount)
                  << "\n";
        } else {
            out() << QStringLiteral("stage %1: %2 weak, hit rate %3, false alarm %4, "
                                    "negatives accepted %5, %6 s")
                         .arg(r.stage)
                         .arg(r.weakCount)
                         .arg(r.hitRate, 0, 'f', 4)
                         .arg(r.falseAlarm, 0, 'f', 4)
                         .arg(r.negativeAcceptance, 0, 'g', 3)
                         .arg(r.elapsedS, 0, 'f', 1)
                  << "\n";
        }
        out().flush();
        bar.update(r.stage + 1, o.numStages);
    };
    TrainingOutcome outcome;
    QString error;
    const bool trained = runTrainingJob(job, planned, stage, &outcome, &error);
    bar.finish();
    if (!trained) {
        err() << "tandem-cli train: " << error << "\n";
        return ExitFailure;
    }
    if (!outcome.stopReason.isEmpty()) {
        out() << outcome.stopReason << "\n";
    }
    const TrainedCascade& cascade = *outcome.cascade;
    out() << "wrote " << outFile << ": " << cascade.stages.size() << " stages, "
          << (cascade.featureType == FeatureType::Lbp ? cascade.lbpFeatures.size()
                                                      : cascade.features.size())
          << " features, " << QString::number(outcome.seconds, 'f', 1) << " s\n";
    return ExitOk;
}

} // namespace tandem::cli
