#include "evaluatecommand.h"

#include <QCommandLineParser>

#include "cliutil.h"
#include "evaluation/cascadeevaluation.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli evaluate --cascade FILE --data DIR [--scale-factor 1.1]\n"
      "                           [--min-neighbours 3] [--iou 0.5] [--min-distance 100]\n"
      "                           [--max-distance 350] [--max-frames N]\n";

} // namespace

int runEvaluate(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("cascade"), QStringLiteral("The cascade XML."), QStringLiteral("FILE")},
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
    if (!read.ok()) {
        err() << "tandem-cli evaluate: " << read.error() << "\n";
        return ExitUsage;
    }
    const QString cascade = parser.value(QStringLiteral("cascade"));
    const QString data = parser.value(QStringLiteral("data"));
    if (cascade.isEmpty() || data.isEmpty()) {
        err() << "tandem-cli evaluate: --cascade and --data are required\n" << usage;
        return ExitUsage;
    }
    CascadeEvaluation r;
    QString error;
    if (!evaluateCascade(cascade, data, o, &r, &error)) {
        err() << "tandem-cli evaluate: " << error << "\n";
        return ExitFailure;
    }
    out() << QStringLiteral("frames=%1 leaders=%2 found=%3 found_percent=%4 "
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
                 .arg(r.leaderFreeFalsePositives)
          << "\n";
    return ExitOk;
}

} // namespace tandem::cli
