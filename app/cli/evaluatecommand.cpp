#include "evaluatecommand.h"

#include <QCommandLineParser>
#include <QDir>

#include "cliutil.h"
#include "detection/viewclass.h"
#include "evaluation/cascadeevaluation.h"
#include "sim/datasetrenderer.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli evaluate (--cascade FILE | --cascades DIR) --data DIR\n"
      "                           [--scale-factor 1.1]\n"
      "                           [--min-neighbours 3] [--iou 0.5] [--min-distance 100]\n"
      "                           [--max-distance 350] [--max-frames N] [--min-visible 0.9]\n"
      "                           [--classes fb_extreme,front_back,...]\n";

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

} // namespace

int runEvaluate(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("cascade"), QStringLiteral("The cascade XML."), QStringLiteral("FILE")},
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
    if (const auto done = parseCommandLine(parser, arguments, "evaluate", usage)) {
        return *done;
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
    if (!cascade.isEmpty()) {
        CascadeEvaluation r;
        if (!evaluateCascade(cascade, data, o, &r, &error)) {
            err() << "tandem-cli evaluate: " << error << "\n";
            return ExitFailure;
        }
        out() << evaluationLine(r) << "\n";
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
    for (const QString& name : wifiCascadeNames()) {
        const CascadeRole role = cascadeRoleFromName(name);
        CascadeEvaluationOptions own = o;
        if (role != CascadeRole::All) {
            own.viewClasses = datasetLabelsForRole(role);
        }
        CascadeEvaluation r;
        if (!evaluateCascade(dir.filePath(name + QStringLiteral(".xml")), data, own, &r, &error)) {
            err() << "tandem-cli evaluate: " << error << "\n";
            return ExitFailure;
        }
        out() << "cascade=" << name << " " << evaluationLine(r) << "\n";
    }
    OrientationEvaluation orientation;
    if (!evaluateOrientation(cascades, data, o, &orientation, &error)) {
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
          << "\n";
    return ExitOk;
}

} // namespace tandem::cli
