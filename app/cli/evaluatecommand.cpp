#include "evaluatecommand.h"

#include <QCommandLineParser>
#include <QDir>
#include <QRegularExpression>
#include <QSaveFile>

#include "cliutil.h"
#include "progressbar.h"
#include "detection/cascadebank.h"
#include "detection/detectorfactory.h"
#include "detection/viewclass.h"
#include "evaluation/cascadeevaluation.h"
#include "evaluation/datasetevaluation.h"
#include "sim/datasetrenderer.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli evaluate (--cascade FILE | --cascades DIR) --data DIR\n"
      "                           [--scale-factor 1.1]\n"
      "                           [--min-neighbours 3] [--iou 0.5] [--min-distance 100]\n"
      "                           [--max-distance 350] [--max-frames N] [--min-visible 0.9]\n"
      "                           [--classes fb_extreme,front_back,...] [--auto-gain]\n"
      "       tandem-cli evaluate --dataset FILE (--cascades-dir DIR | --cascade FILE...\n"
      "                           | --detector bow --model MODEL.yml [--score-threshold S])\n"
      "                           [--iou 0.5] [--min-neighbours N] [--min-percentage P]\n"
      "                           [--tracking] [--sweep-min-neighbours A:B] [--csv FILE]\n"
      "                           [--bank-search gated|every] [--edge-reach R]\n"
      "                           [--history detected|selected] [--auto-gain]\n";

QString evaluationLine(const CascadeEvaluation& r)
{
    return QStringLiteral("frames=%1 leaders=%2 found=%3 found_percent=%4 "
                          "false_positives_per_frame=%5 overlapping=%6 mean_best_iou=%7 "
                          "leader_free_frames=%8 leader_free_false_positives=%9")
        .arg(r.frames)
        .arg(r.leaders)
        .arg(r.found)
        .arg(r.foundPercent(), 0, 'f', 1)
        .arg(r.falsePositivesPerFrame(), 0, 'f', 3)
        .arg(r.overlapping)
        .arg(r.meanBestIou, 0, 'f', 3)
        .arg(r.leaderFreeFrames)
        .arg(r.leaderFreeFalsePositives);
}

/** One line per light when the data set was rendered in more than one (`render --light
 *  mixed`): `PREFIXlight=dim frames=.. leaders=.. found=.. found_percent=..
 *  false_positives_per_frame=..`. */
QString lightLines(const QString& prefix, const CascadeEvaluation& r)
{
    QString lines;
    if (r.byLight.size() < 2) {
        return lines;
    }
    for (const LightEvaluation& l : r.byLight) {
        lines += QStringLiteral("%1light=%2 frames=%3 leaders=%4 found=%5 found_percent=%6 "
                                "false_positives_per_frame=%7\n")
                     .arg(prefix, l.light)
                     .arg(l.frames)
                     .arg(l.leaders)
                     .arg(l.found)
                     .arg(l.foundPercent(), 0, 'f', 1)
                     .arg(l.falsePositivesPerFrame(), 0, 'f', 3);
    }
    return lines;
}

/** `TP=.. FP=.. FN=.. TN=.. precision=.. recall=.. f=..` */
QString countsLine(const DetectionCounts& c)
{
    return QStringLiteral("TP=%1 FP=%2 FN=%3 TN=%4 precision=%5 recall=%6 f=%7")
        .arg(c.truePositives)
        .arg(c.falsePositives)
        .arg(c.falseNegatives)
        .arg(c.trueNegatives)
        .arg(c.precision(), 0, 'f', 3)
        .arg(c.recall(), 0, 'f', 3)
        .arg(c.fMeasure(), 0, 'f', 3);
}

QString scoreLine(const DetectionCounts& c, double msPerFrame)
{
    return countsLine(c) + QStringLiteral(" ms_per_frame=%1").arg(msPerFrame, 0, 'f', 2);
}

/**
 * The dataset form: the Detector (bank, search, decision) over an imglab dataset's images, the
 * decided window of each frame matched to its boxes.
 */
int runEvaluateDataset(const QCommandLineParser& parser)
{
    DetectorSpec spec = DetectorSpec::ofCascades(
        parser.values(QStringLiteral("cascade")), parser.value(QStringLiteral("cascades-dir")));
    if (QString why; !readDetectorKind(parser, &spec, &why)) {
        err() << "tandem-cli evaluate: " << why << "\n" << usage;
        return ExitUsage;
    }
    const bool bow = !spec.bowModel.isEmpty();
    OptionReader read(parser);
    DatasetEvaluationOptions o;
    o.decision = spec.defaultDecision();
    o.minIou = read.number(QStringLiteral("iou"), o.minIou, 0.01, 1.0);
    // Unless given, the kind's own (DetectorSpec::defaultDecision()).
    o.decision.minNeighbours
        = read.integer(QStringLiteral("min-neighbours"), o.decision.minNeighbours, 0, 100000);
    o.decision.minPercentage
        = read.number(QStringLiteral("min-percentage"), o.decision.minPercentage, 0.0, 100.0);
    o.decision.historyCount = readHistoryCount(read, o.decision.historyCount);
    o.search.tracking = parser.isSet(QStringLiteral("tracking"));
    if (QString why; !readSearchSpeed(parser, &o.search, &why)) {
        err() << "tandem-cli evaluate: " << why << "\n";
        return ExitUsage;
    }
    if (o.search.agents) {
        err() << "tandem-cli evaluate: --agents: the evaluations take one robot per frame\n";
        return ExitUsage;
    }
    if (!read.ok()) {
        err() << "tandem-cli evaluate: " << read.error() << "\n";
        return ExitUsage;
    }
    std::optional<std::pair<int, int>> sweep;
    if (parser.isSet(QStringLiteral("sweep-min-neighbours"))) {
        const QString value = parser.value(QStringLiteral("sweep-min-neighbours"));
        static const QRegularExpression form(
            QStringLiteral("^\\s*(\\d{1,6})\\s*:\\s*(\\d{1,6})\\s*$"));
        const auto match = form.match(value);
        if (!match.hasMatch() || match.captured(1).toInt() > match.captured(2).toInt()) {
            err() << "tandem-cli evaluate: --sweep-min-neighbours: '" << value
                  << "' is not of the form A:B with 0 <= A <= B (e.g. 0:20)\n";
            return ExitUsage;
        }
        sweep = std::make_pair(match.captured(1).toInt(), match.captured(2).toInt());
    }
    for (const char* other : {"data", "cascades", "scale-factor", "min-distance", "max-distance",
             "max-frames", "min-visible", "classes"}) {
        if (parser.isSet(QString::fromLatin1(other))) {
            err() << "tandem-cli evaluate: --" << other << " goes with --data, not --dataset\n";
            return ExitUsage;
        }
    }
    if (!bow && spec.cascadeFiles.isEmpty() == spec.cascadesDir.isEmpty()) {
        err() << "tandem-cli evaluate: --dataset takes either --cascades-dir DIR or one or more "
                 "--cascade FILE\n"
              << usage;
        return ExitUsage;
    }
    const QString datasetPath = parser.value(QStringLiteral("dataset"));
    // Loaded once before any work (a missing file is named at once); the first run takes it,
    // a sweep's further runs load their own.
    QStringList errors;
    std::unique_ptr<DetectorKind> first = loadDetectorKind(spec, &errors);
    if (!first || !errors.isEmpty()) {
        err() << "tandem-cli evaluate: " << errors.join(QLatin1Char('\n')) << "\n";
        return ExitFailure;
    }
    // One detection run; with tracking on the search follows the decisions, so every threshold
    // of a sweep needs a run of its own.
    const auto evaluate = [&](const DecisionOptions& decision) -> std::optional<DatasetEvaluation> {
        DatasetEvaluationOptions run = o;
        run.decision = decision;
        QString error;
        ProgressBar bar(QStringLiteral("evaluate"), [](int done, int total) {
            if (done % 100 == 0 || done == total) {
                err() << "evaluated " << done << "/" << total << "\n";
                err().flush();
            }
        });
        auto result = DatasetEvaluation::run(datasetPath,
            first ? std::move(first) : loadDetectorKind(spec, &errors), run, &error,
            [&bar](int done, int total) { bar.update(done, total); });
        bar.finish();
        if (!result) {
            err() << "tandem-cli evaluate: " << error << "\n";
        }
        return result;
    };
    std::optional<DatasetEvaluation> evaluation = evaluate(o.decision);
    if (!evaluation) {
        return ExitFailure;
    }
    if (sweep) {
        for (int n = sweep->first; n <= sweep->second; ++n) {
            DecisionOptions d = o.decision;
            d.minNeighbours = n;
            if (evaluation->isReplayExact() || n == o.decision.minNeighbours) {
                out() << "min_neighbours=" << n << " "
                      << scoreLine(evaluation->score(d).counts, evaluation->msPerFrame()) << "\n";
            } else {
                const std::optional<DatasetEvaluation> again = evaluate(d);
                if (!again) {
                    return ExitFailure;
                }
                out() << "min_neighbours=" << n << " "
                      << scoreLine(again->score().counts, again->msPerFrame()) << "\n";
            }
            out().flush();
        }
    }
    const DatasetScore score = evaluation->score();
    for (int k = 0; k < int(score.perCascade.size()); ++k) {
        out() << "cascade=" << evaluation->cascadeNames().value(k) << " "
              << countsLine(score.perCascade[size_t(k)]) << "\n";
    }
    if (parser.isSet(QStringLiteral("csv"))) {
        const QString path = parser.value(QStringLiteral("csv"));
        QSaveFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::Text)
            || file.write(datasetEvaluationCsv(*evaluation, score).toUtf8()) < 0
            || !file.commit()) {
            err() << "tandem-cli evaluate: " << path
                  << ": cannot be written: " << file.errorString() << "\n";
            return ExitFailure;
        }
    }
    out() << scoreLine(score.counts, evaluation->msPerFrame()) << "\n";
    return ExitOk;
}

} // namespace

int runEvaluate(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("cascade"), QStringLiteral("The cascade XML (with --dataset: repeatable)."),
            QStringLiteral("FILE")},
        {QStringLiteral("dataset"),
            QStringLiteral("An imglab dataset: the Detector's decided window on each image "
                           "against its boxes."),
            QStringLiteral("FILE")},
        {QStringLiteral("cascades-dir"),
            QStringLiteral("With --dataset: every *.xml of DIR as the bank."),
            QStringLiteral("DIR")},
        {QStringLiteral("min-percentage"),
            QStringLiteral("With --dataset: share in % of the last 10 frames (default 50)."),
            QStringLiteral("P")},
        {QStringLiteral("tracking"),
            QStringLiteral("With --dataset: track across the images (default: full search).")},
        {QStringLiteral("sweep-min-neighbours"),
            QStringLiteral("With --dataset: one line per min_neighbours from A to B first."),
            QStringLiteral("A:B")},
        {QStringLiteral("csv"), QStringLiteral("With --dataset: one row per image to FILE."),
            QStringLiteral("FILE")},
        {QStringLiteral("cascades"),
            QStringLiteral("A folder with the five wifi_*.xml: each on the leaders of its view "
                           "classes, then how well the oriented ones tell front/back from side."),
            QStringLiteral("DIR")},
        {QStringLiteral("data"), QStringLiteral("A folder written by tandem-cli render."),
            QStringLiteral("DIR")},
        {QStringLiteral("scale-factor"), QStringLiteral("detectMultiScale's (default 1.1)."),
            QStringLiteral("F")},
        {QStringLiteral("min-neighbours"), QStringLiteral("detectMultiScale's (default 3)."),
            QStringLiteral("N")},
        {QStringLiteral("iou"), QStringLiteral("IoU for a leader to count as found (0.5)."),
            QStringLiteral("R")},
        {QStringLiteral("min-distance"), QStringLiteral("Leaders from this distance, cm (100)."),
            QStringLiteral("CM")},
        {QStringLiteral("max-distance"), QStringLiteral("Leaders up to this distance, cm (350)."),
            QStringLiteral("CM")},
        {QStringLiteral("max-frames"), QStringLiteral("Only the first N frames."),
            QStringLiteral("N")},
        {QStringLiteral("min-visible"),
            QStringLiteral("Count leaders with at least this share of their body in view (0.9)."),
            QStringLiteral("F")},
        {QStringLiteral("classes"),
            QStringLiteral("Count only leaders of these view classes (comma-separated)."),
            QStringLiteral("LIST")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    parser.addOptions(detectorKindOptions());
    parser.addOptions(searchSpeedOptions());
    parser.addOption(historyCountOption());
    if (const auto done = parseCommandLine(parser, arguments, "evaluate", usage)) {
        return *done;
    }
    if (parser.isSet(QStringLiteral("dataset"))) {
        return runEvaluateDataset(parser);
    }
    for (const char* other :
        {"cascades-dir", "min-percentage", "history", "tracking", "sweep-min-neighbours", "csv",
            "detector", "model", "score-threshold", "bank-search", "edge-reach"}) {
        if (parser.isSet(QString::fromLatin1(other))) {
            err() << "tandem-cli evaluate: --" << other << " goes with --dataset\n" << usage;
            return ExitUsage;
        }
    }
    OptionReader read(parser);
    CascadeEvaluationOptions o;
    o.scaleFactor = read.number(QStringLiteral("scale-factor"), o.scaleFactor, 1.01, 10.0);
    o.minNeighbours = read.integer(QStringLiteral("min-neighbours"), o.minNeighbours, 0, 1000);
    o.minIou = read.number(QStringLiteral("iou"), o.minIou, 0.01, 1.0);
    o.minDistanceCm = read.number(QStringLiteral("min-distance"), o.minDistanceCm, 0, 100000);
    o.maxDistanceCm = read.number(QStringLiteral("max-distance"), o.maxDistanceCm, 0, 100000);
    o.maxFrames = read.integer(QStringLiteral("max-frames"), -1, 1, 1 << 30);
    o.minVisibleFraction
        = read.number(QStringLiteral("min-visible"), o.minVisibleFraction, 0.0, 1.0);
    o.autoGain = parser.isSet(QStringLiteral("auto-gain"));
    if (parser.isSet(QStringLiteral("classes"))) {
        o.viewClasses
            = parser.value(QStringLiteral("classes")).split(QLatin1Char(','), Qt::SkipEmptyParts);
    }
    if (!read.ok()) {
        err() << "tandem-cli evaluate: " << read.error() << "\n";
        return ExitUsage;
    }
    const QString cascade = parser.value(QStringLiteral("cascade"));
    const QString cascades = parser.value(QStringLiteral("cascades"));
    const QString data = parser.value(QStringLiteral("data"));
    if (cascade.isEmpty() == cascades.isEmpty() || data.isEmpty()) {
        err() << "tandem-cli evaluate: --data and one of --cascade or --cascades are required\n"
              << usage;
        return ExitUsage;
    }
    QString error;
    // A bar per run over the data set on a terminal; nothing otherwise (as before).
    const auto withBar = [](CascadeEvaluationOptions options, const QString& label,
                             const std::function<bool(const CascadeEvaluationOptions&)>& run) {
        ProgressBar bar(label);
        options.progress = [&bar](int done, int total) { bar.update(done, total); };
        return run(options);
    };
    if (!cascade.isEmpty()) {
        CascadeEvaluation r;
        if (!withBar(o, QFileInfo(cascade).completeBaseName(),
                [&](const CascadeEvaluationOptions& with) {
                    return evaluateCascade(cascade, data, with, &r, &error);
                })) {
            err() << "tandem-cli evaluate: " << error << "\n";
            return ExitFailure;
        }
        out() << evaluationLine(r) << "\n" << lightLines({}, r);
        return ExitOk;
    }
    // The bank: each cascade counted on the leaders of the classes it was trained on. All five
    // are loaded first, so that a missing one is reported before the others have run.
    const QDir dir(cascades);
    for (const QString& name : wifiCascadeNames()) {
        cv::CascadeClassifier check;
        if (!loadCascadeFile(dir.filePath(name + QStringLiteral(".xml")), &check, &error)) {
            err() << "tandem-cli evaluate: " << error << "\n";
            return ExitFailure;
        }
    }
    QString byLight; // after the lines that were there before the light levels
    for (const QString& name : wifiCascadeNames()) {
        const CascadeRole role = cascadeRoleFromName(name);
        CascadeEvaluationOptions own = o;
        if (role != CascadeRole::All) {
            own.viewClasses = datasetLabelsForRole(role);
        }
        CascadeEvaluation r;
        if (!withBar(own, name, [&](const CascadeEvaluationOptions& with) {
                return evaluateCascade(
                    dir.filePath(name + QStringLiteral(".xml")), data, with, &r, &error);
            })) {
            err() << "tandem-cli evaluate: " << error << "\n";
            return ExitFailure;
        }
        out() << "cascade=" << name << " " << evaluationLine(r) << "\n";
        byLight += lightLines(QStringLiteral("cascade=%1 ").arg(name), r);
    }
    OrientationEvaluation orientation;
    if (!withBar(o, QStringLiteral("orientation"), [&](const CascadeEvaluationOptions& with) {
            return evaluateOrientation(cascades, data, with, &orientation, &error);
        })) {
        err() << "tandem-cli evaluate: " << error << "\n";
        return ExitFailure;
    }
    out() << QStringLiteral("orientation leaders=%1 told_apart=%2 told_apart_percent=%3 "
                            "front_back=%4/%5 side=%6/%7 undetected=%8")
                 .arg(orientation.leaders)
                 .arg(orientation.correct)
                 .arg(orientation.correctPercent(), 0, 'f', 1)
                 .arg(orientation.frontBackCorrect)
                 .arg(orientation.frontBackLeaders)
                 .arg(orientation.sideCorrect)
                 .arg(orientation.sideLeaders)
                 .arg(orientation.undecided)
          << "\n";
    out() << QStringLiteral("yaw leaders=%1 estimated=%2 median_error_deg=%3 within_30_deg=%4 "
                            "within_30_percent=%5")
                 .arg(orientation.yawLeaders)
                 .arg(orientation.yawEstimated)
                 .arg(orientation.medianYawErrorDeg, 0, 'f', 1)
                 .arg(orientation.yawWithin30)
                 .arg(orientation.yawEstimated
                         ? 100.0 * orientation.yawWithin30 / orientation.yawEstimated
                         : 0.0,
                     0, 'f', 1)
          << "\n"
          << byLight;
    return ExitOk;
}

} // namespace tandem::cli
