#include "posturescommand.h"

#include <QCommandLineParser>
#include <QSaveFile>

#include "cliutil.h"
#include "progressbar.h"
#include "evaluation/posturetable.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli postures --cascades DIR [--frames 90] [--seed 1]\n"
      "                           [--yaws 0,90,30,60] [--distances 100,200,300]\n"
      "                           [--scale-factor 1.1] [--min-neighbours 3] [--iou 0.5]\n"
      "                           [--csv FILE]\n";

/** A comma-separated list of numbers, or an error naming the option. */
bool numbers(const QCommandLineParser& parser, const QString& name, double min, double max,
    std::vector<double>* values, QString* error)
{
    if (!parser.isSet(name)) {
        return true;
    }
    values->clear();
    for (const QString& item : parser.value(name).split(QLatin1Char(','))) {
        bool ok = false;
        const double v = item.trimmed().toDouble(&ok);
        if (!ok || v < min || v > max) {
            *error = QStringLiteral("--%1: '%2' is not a number from %3 to %4")
                         .arg(name, item)
                         .arg(min)
                         .arg(max);
            return false;
        }
        values->push_back(v);
    }
    return true;
}

} // namespace

int runPostures(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("cascades"), QStringLiteral("A folder with the five wifi_*.xml."),
            QStringLiteral("DIR")},
        {QStringLiteral("frames"), QStringLiteral("Frames per case (90)."), QStringLiteral("N")},
        {QStringLiteral("seed"), QStringLiteral("Seed of the rooms (1)."), QStringLiteral("N")},
        {QStringLiteral("yaws"), QStringLiteral("Postures, relative yaw in degrees (0,90,30,60)."),
            QStringLiteral("LIST")},
        {QStringLiteral("distances"), QStringLiteral("Distances in cm (100,200,300)."),
            QStringLiteral("LIST")},
        {QStringLiteral("scale-factor"), QStringLiteral("detectMultiScale's (default 1.1)."),
            QStringLiteral("F")},
        {QStringLiteral("min-neighbours"), QStringLiteral("detectMultiScale's (default 3)."),
            QStringLiteral("N")},
        {QStringLiteral("iou"), QStringLiteral("IoU for a detection to count (0.5)."),
            QStringLiteral("R")},
        {QStringLiteral("csv"), QStringLiteral("Also write the table as CSV."),
            QStringLiteral("FILE")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    if (const auto done = parseCommandLine(parser, arguments, "postures", usage)) {
        return *done;
    }
    OptionReader read(parser);
    PostureTableOptions o;
    o.cascadeDir = parser.value(QStringLiteral("cascades"));
    o.frames = read.integer(QStringLiteral("frames"), o.frames, 1, 100000);
    o.seed = std::uint32_t(read.integer(QStringLiteral("seed"), int(o.seed), 0, 1 << 30));
    o.scaleFactor = read.number(QStringLiteral("scale-factor"), o.scaleFactor, 1.01, 10.0);
    o.minNeighbours = read.integer(QStringLiteral("min-neighbours"), o.minNeighbours, 0, 1000);
    o.minIou = read.number(QStringLiteral("iou"), o.minIou, 0.01, 1.0);
    QString error;
    if (!read.ok()) {
        error = read.error();
    } else if (!numbers(parser, QStringLiteral("yaws"), -180, 180, &o.yawsDeg, &error)
        || !numbers(parser, QStringLiteral("distances"), 60, 1000, &o.distancesCm, &error)) {
    } else if (o.cascadeDir.isEmpty()) {
        error = QStringLiteral("--cascades is required");
    }
    if (!error.isEmpty()) {
        err() << "tandem-cli postures: " << error << "\n" << usage;
        return ExitUsage;
    }
    PostureTable table;
    ProgressBar bar(QStringLiteral("postures"),
        [](int done, int total) { err() << "case " << done << "/" << total << "\n"; });
    const bool ran = runPostureTable(
        o, &table, &error, [&bar](int done, int total) { bar.update(done, total); });
    bar.finish();
    if (!ran) {
        err() << "tandem-cli postures: " << error << "\n";
        return ExitFailure;
    }
    out() << table.markdown();
    if (parser.isSet(QStringLiteral("csv"))) {
        QSaveFile file(parser.value(QStringLiteral("csv")));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Text)
            || file.write(table.csv().toUtf8()) < 0 || !file.commit()) {
            err() << "tandem-cli postures: " << file.fileName()
                  << ": cannot be written: " << file.errorString() << "\n";
            return ExitFailure;
        }
    }
    return ExitOk;
}

} // namespace tandem::cli
