#include "detectcommand.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <QCommandLineParser>
#include <QJsonDocument>

#include "cliutil.h"
#include "detection/detectorfactory.h"
#include "detection/detectionformat.h"
#include "detection/detector.h"
#include "estimation/orderstatistics.h"
#include "install/datapaths.h"
#include "video/framesource.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli detect [--cascade FILE]... [--cascades-dir DIR] [--scale-factor F]\n"
      "         [--min-size WxH] [--max-size WxH] [--min-neighbours N] [--min-percentage P]\n"
      "         [--history detected|selected] [--no-tracking] [--max-frames N] [--stats] [--format "
      "csv|json] [--equalize] [--auto-gain]\n"
      "         [--evaluator tandem|opencv] [--bank-search gated|every] [--edge-reach R]\n"
      "         [--agents [--full-search-every K] [--near-search F]] [--detector cascades|bow "
      "--model MODEL.yml] INPUT\n";

} // namespace

int runDetect(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Runs every cascade on each frame of INPUT (an image, a folder of images sorted by name, "
        "a video file or a stream URL) and prints, per frame and cascade, the raw hits, the "
        "neighbour count and the representative window. Without --cascade or --cascades-dir: "
        "the shipped Wifibot cascades (share/tandem/cascades)."));
    parser.addOptions({
        {QStringLiteral("cascade"), QStringLiteral("Cascade XML file (repeatable)."),
            QStringLiteral("FILE")},
        {QStringLiteral("cascades-dir"), QStringLiteral("Load every *.xml of DIR."),
            QStringLiteral("DIR")},
        {QStringLiteral("scale-factor"),
            QStringLiteral("Window growth per scale step (default 1/0.95 = 1.0526)."),
            QStringLiteral("F")},
        {QStringLiteral("min-size"), QStringLiteral("Smallest window (default: the cascade's)."),
            QStringLiteral("WxH")},
        {QStringLiteral("max-size"), QStringLiteral("Largest window (default: the frame)."),
            QStringLiteral("WxH")},
        {QStringLiteral("min-neighbours"),
            QStringLiteral("A cascade detects when its neighbours exceed N (default 3)."),
            QStringLiteral("N")},
        {QStringLiteral("min-percentage"),
            QStringLiteral("Share in % of the last 10 frames the selected cascade must exceed "
                           "(default 50)."),
            QStringLiteral("P")},
        {QStringLiteral("no-tracking"), QStringLiteral("Full search in every frame.")},
        {QStringLiteral("equalize"), QStringLiteral("Equalise the grey frame's histogram.")},
        {QStringLiteral("evaluator"),
            QStringLiteral("tandem (default: Tandem's vectorised evaluator for stump-based Haar "
                           "cascades, same raw hits) or opencv (cv::CascadeClassifier for all)."),
            QStringLiteral("tandem|opencv")},
        {QStringLiteral("max-frames"), QStringLiteral("Stop after N frames."), QStringLiteral("N")},
        {QStringLiteral("format"),
            QStringLiteral("csv (default) or json (one object per frame "
                           "per line)."),
            QStringLiteral("csv|json")},
        {QStringLiteral("stats"),
            QStringLiteral("Print 'frames=N detect_ms_mean=X detect_ms_p95=Y full_ms_mean=F "
                           "tracking_ms_mean=T full_frames=K' on stderr.")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    parser.addOptions(detectorKindOptions());
    parser.addOptions(searchSpeedOptions());
    parser.addOption(historyCountOption());
    parser.addPositionalArgument(QStringLiteral("INPUT"),
        QStringLiteral("Image, folder of images, video file or stream URL."));

    if (const auto done = parseCommandLine(parser, arguments, "detect", usage)) {
        return *done;
    }
    const QStringList positional = parser.positionalArguments().mid(1);
    if (positional.size() != 1) {
        err() << "tandem-cli detect: "
              << (positional.isEmpty() ? QStringLiteral("INPUT is missing")
                                       : QStringLiteral("one INPUT expected, got %1: %2")
                                             .arg(positional.size())
                                             .arg(positional.join(QLatin1Char(' '))))
              << "\n"
              << usage;
        return ExitUsage;
    }

    DetectorSpec spec = DetectorSpec::ofCascades(
        parser.values(QStringLiteral("cascade")), parser.value(QStringLiteral("cascades-dir")));
    if (QString why; !readDetectorKind(parser, &spec, &why)) {
        err() << "tandem-cli detect: " << why << "\n" << usage;
        return ExitUsage;
    }
    OptionReader read(parser);
    SearchOptions search;
    search.scaleFactor
        = read.number(QStringLiteral("scale-factor"), search.scaleFactor, 1.01, 10.0);
    search.minSize = read.size(QStringLiteral("min-size"));
    search.maxSize = read.size(QStringLiteral("max-size"));
    search.tracking = !parser.isSet(QStringLiteral("no-tracking"));
    search.equalizeHistogram = parser.isSet(QStringLiteral("equalize"));
    if (QString why; !readSearchSpeed(parser, &search, &why)) {
        err() << "tandem-cli detect: " << why << "\n";
        return ExitUsage;
    }
    DecisionOptions decision = spec.defaultDecision();
    // Unless given, the kind's own (DetectorSpec::defaultDecision()).
    decision.minNeighbours
        = read.integer(QStringLiteral("min-neighbours"), decision.minNeighbours, 0, 100000);
    decision.minPercentage
        = read.number(QStringLiteral("min-percentage"), decision.minPercentage, 0.0, 100.0);
    decision.historyCount = readHistoryCount(read, decision.historyCount);
    const int maxFrames = read.integer(QStringLiteral("max-frames"), -1, 1, 1 << 30);
    const QString format = read.choice(QStringLiteral("format"), QStringLiteral("csv"),
        {QStringLiteral("csv"), QStringLiteral("json")});
    search.ownEvaluator = read.choice(QStringLiteral("evaluator"), QStringLiteral("tandem"),
                              {QStringLiteral("tandem"), QStringLiteral("opencv")})
        == QLatin1String("tandem");
    if (!read.ok()) {
        err() << "tandem-cli detect: " << read.error() << "\n";
        return ExitUsage;
    }
    if (search.maxSize.area() > 0 && search.minSize.area() > 0
        && (search.maxSize.width < search.minSize.width
            || search.maxSize.height < search.minSize.height)) {
        err() << "tandem-cli detect: --max-size must not be smaller than --min-size\n";
        return ExitUsage;
    }

    const bool shipped = spec.isEmpty();
    if (shipped) {
        spec.cascadesDir = dataPath(QStringLiteral("cascades"));
    }
    QStringList errors;
    std::unique_ptr<DetectorKind> kind = loadDetectorKind(spec, &errors);
    if (!kind || !errors.isEmpty()) {
        err() << "tandem-cli detect: " << errors.join(QLatin1Char('\n'))
              << (shipped ? " (the shipped cascades; --cascade FILE or --cascades-dir DIR "
                            "names others)"
                          : "")
              << "\n";
        return ExitFailure;
    }

    QString error;
    const auto source = openFrameSource(positional.first(), &error);
    if (!source) {
        err() << "tandem-cli detect: " << error << "\n";
        return ExitFailure;
    }

    const QStringList names = kind->names();
    Detector detector(std::move(kind), search, decision);
    if (format == QLatin1String("csv")) {
        out() << detectionCsvHeader() << "\n";
    }
    std::vector<double> times;
    long agentsSum = 0;
    // Per search mode: a full search acquires, tracking keeps (issue: acquisition's cost).
    double fullMsSum = 0.0;
    double trackingMsSum = 0.0;
    int fullFrames = 0;
    Frame frame;
    while ((maxFrames < 0 || int(times.size()) < maxFrames) && source->read(frame)) {
        const FrameDetection result = detector.detect(frame.image);
        times.push_back(result.detectMs);
        agentsSum += long(result.agents.size());
        if (result.mode == SearchMode::Full) {
            fullMsSum += result.detectMs;
            ++fullFrames;
        } else {
            trackingMsSum += result.detectMs;
        }
        if (format == QLatin1String("csv")) {
            for (const QString& row : detectionCsvRows(frame.index, frame.name, result, names)) {
                out() << row << "\n";
            }
        } else {
            out() << QJsonDocument(detectionToJson(frame.index, frame.name, result, names))
                         .toJson(QJsonDocument::Compact)
                  << "\n";
        }
        out().flush();
    }
    const bool failed = !source->errorString().isEmpty();
    if (failed) {
        err() << "tandem-cli detect: " << source->errorString() << "\n";
    }
    if (parser.isSet(QStringLiteral("stats"))) {
        const double mean = times.empty()
            ? 0.0
            : std::accumulate(times.begin(), times.end(), 0.0) / double(times.size());
        const int trackingFrames = int(times.size()) - fullFrames;
        err() << QStringLiteral("frames=%1 detect_ms_mean=%2 detect_ms_p95=%3 full_ms_mean=%4 "
                                "tracking_ms_mean=%5 full_frames=%6")
                     .arg(times.size())
                     .arg(mean, 0, 'f', 3)
                     .arg(quantile(times, 0.95), 0, 'f', 3)
                     .arg(fullFrames ? fullMsSum / fullFrames : 0.0, 0, 'f', 3)
                     .arg(trackingFrames ? trackingMsSum / trackingFrames : 0.0, 0, 'f', 3)
                     .arg(fullFrames);
        if (search.agents) {
            err() << QStringLiteral(" agents_mean=%1")
                         .arg(times.empty() ? 0.0 : double(agentsSum) / double(times.size()), 0,
                             'f', 2);
        }
        err() << "\n";
    }
    err().flush();
    return failed ? ExitFailure : ExitOk;
}

} // namespace tandem::cli
