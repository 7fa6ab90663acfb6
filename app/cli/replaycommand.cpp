#include "replaycommand.h"

#include <QCommandLineParser>

#include "cliutil.h"
#include "detection/detector.h"
#include "video/replaysource.h"
#include "video/sessiondetector.h"

namespace tandem::cli {

namespace {

const char* const replayUsage = "Usage: tandem-cli replay DIR [--check] [--cascades DIR]\n";

QString describe(const TelemetryDetection& d)
{
    const QString window = d.window ? QStringLiteral("%1,%2,%3,%4")
                                          .arg(d.window->x)
                                          .arg(d.window->y)
                                          .arg(d.window->width)
                                          .arg(d.window->height)
                                    : QStringLiteral("none");
    QStringList hits;
    for (const auto& [raw, neighbours] : d.cascadeHits) {
        hits << QStringLiteral("%1:%2").arg(raw).arg(neighbours);
    }
    return QStringLiteral("search=%1 selected=%2 hit=%3 view_class=%4 window=%5 cascade_hits=%6")
        .arg(d.search)
        .arg(d.selected)
        .arg(d.hit ? 1 : 0)
        .arg(d.viewClass, window, hits.join(QLatin1Char(' ')));
}

} // namespace

int runReplay(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("check"),
            QStringLiteral("Compare every frame's detection with the recorded one; exit 1 on "
                           "any difference.")},
        {QStringLiteral("cascades"),
            QStringLiteral("Load the recorded cascades' files from this folder instead."),
            QStringLiteral("DIR")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    parser.addPositionalArgument(QStringLiteral("DIR"), QStringLiteral("A session folder."));
    if (const auto done = parseCommandLine(parser, arguments, "replay", replayUsage)) {
        return *done;
    }
    const QStringList positional = parser.positionalArguments().mid(1);
    if (positional.size() != 1) {
        err() << "tandem-cli replay: one session folder expected\n" << replayUsage;
        return ExitUsage;
    }
    const bool check = parser.isSet(QStringLiteral("check"));
    QString error;
    const auto replay = ReplaySource::open(positional.first(), &error);
    if (!replay) {
        err() << "tandem-cli replay: " << error << "\n";
        return ExitFailure;
    }
    // The detector as it was recorded: the same cascade files, in the same order, and options.
    QStringList warnings;
    const std::unique_ptr<Detector> detector = sessionDetector(
        replay->settings(), parser.value(QStringLiteral("cascades")), &warnings, &error);
    if (!detector) {
        err() << "tandem-cli replay: " << error << "\n";
        return ExitFailure;
    }
    for (const QString& warning : warnings) {
        err() << "tandem-cli replay: warning: " << warning << "\n";
    }

    if (!check) {
        out() << "frame,t_s,search,selected,hit,view_class,x,y,width,height,cascade_hits\n";
    }
    int frames = 0;
    int matched = 0;
    Frame frame;
    while (replay->read(frame)) {
        ++frames;
        const TelemetryRow& row = *replay->row();
        applySettingsChange(*detector, row); // as the recording changed them, at this frame
        const TelemetryDetection replayed = telemetryDetection(detector->detect(frame.image));
        if (!check) {
            const auto& w = replayed.window;
            QStringList hits;
            for (const auto& [raw, neighbours] : replayed.cascadeHits) {
                hits << QStringLiteral("%1:%2").arg(raw).arg(neighbours);
            }
            out() << frame.index << ',' << QString::number(row.tS, 'f', 3) << ',' << replayed.search
                  << ',' << replayed.selected << ',' << (replayed.hit ? 1 : 0) << ','
                  << replayed.viewClass << ','
                  << (w ? QStringLiteral("%1,%2,%3,%4")
                                 .arg(w->x)
                                 .arg(w->y)
                                 .arg(w->width)
                                 .arg(w->height)
                        : QStringLiteral(",,,"))
                  << ',' << hits.join(QLatin1Char(' ')) << '\n';
            continue;
        }
        if (row.detection && *row.detection == replayed) {
            ++matched;
        } else if (frames - 1 == matched) {
            err() << "tandem-cli replay: first mismatch at frame " << frame.index << " (t_s "
                  << QString::number(row.tS, 'f', 3) << "): recorded "
                  << (row.detection ? describe(*row.detection) : QStringLiteral("no detection"))
                  << "; replayed " << describe(replayed) << "\n";
        }
    }
    if (!replay->errorString().isEmpty()) {
        err() << "tandem-cli replay: " << replay->errorString() << "\n";
        return ExitFailure;
    }
    if (check) {
        out() << "frames=" << frames << " matched=" << matched << "\n";
        return matched == frames ? ExitOk : ExitFailure;
    }
    err() << "frames=" << frames << "\n";
    return ExitOk;
}

} // namespace tandem::cli
