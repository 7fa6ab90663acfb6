#include "rendercommand.h"

#include <chrono>

#include <opencv2/imgcodecs.hpp>

#include <QCommandLineParser>
#include <QFile>

#include "cliutil.h"
#include "progressbar.h"
#include "detection/viewclass.h"
#include "sim/crossingrobots.h"
#include "sim/datasetrenderer.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli render --out DIR --count N --seed S [--leader-free FRACTION]\n"
      "                         [--sequence --trajectory T [--robots N]] [--backgrounds DIR]\n"
      "                         [--fps F]\n"
      "                         [--view-classes fb_extreme,front_back,diagonal,side,...]\n"
      "                         [--light normal|dim|bright|backlit|mixed] [--light-level L]\n"
      "       tandem-cli render --contact-sheet FILE [--seed S]\n";

} // namespace

int runRender(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("out"), QStringLiteral("Folder to write images/, dataset.xml, truth.csv."),
            QStringLiteral("DIR")},
        {QStringLiteral("count"), QStringLiteral("Number of frames."), QStringLiteral("N")},
        {QStringLiteral("seed"), QStringLiteral("Seed: the same seed renders the same frames."),
            QStringLiteral("S")},
        {QStringLiteral("leader-free"),
            QStringLiteral("Share (0-1) of random frames without a leader (default 0)."),
            QStringLiteral("FRACTION")},
        {QStringLiteral("sequence"),
            QStringLiteral(
                "Consecutive frames of a drive: follower still, leader on --trajectory.")},
        {QStringLiteral("trajectory"),
            QStringLiteral("circle (default), line, figure8, stopgo or random."),
            QStringLiteral("T")},
        {QStringLiteral("robots"),
            QStringLiteral("A sequence's robots, the leader included (1-4; default 1): the others "
                           "cross the camera's line of sight; truth.csv has a row per robot."),
            QStringLiteral("N")},
        {QStringLiteral("fps"), QStringLiteral("Frame rate of a sequence (default 15)."),
            QStringLiteral("F")},
        {QStringLiteral("backgrounds"),
            QStringLiteral("Folder of photographs to paint on the walls."), QStringLiteral("DIR")},
        {QStringLiteral("view-classes"),
            QStringLiteral("Random frames: only leaders of these view classes (comma-separated)."),
            QStringLiteral("LIST")},
        {QStringLiteral("light"),
            QStringLiteral("The light: normal (default), dim, bright, backlit, or mixed (each "
                           "frame one of the four)."),
            QStringLiteral("L")},
        {QStringLiteral("light-level"),
            QStringLiteral("Multiplies the sun and ambient light (0.05-4; default the --light's "
                           "own: dim 0.35, bright 1.8, else 1)."),
            QStringLiteral("L")},
        {QStringLiteral("contact-sheet"),
            QStringLiteral("Only write a grid of renders (yaws x distances) to FILE (PNG)."),
            QStringLiteral("FILE")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    if (const auto done = parseCommandLine(parser, arguments, "render", usage)) {
        return *done;
    }
    if (parser.isSet(QStringLiteral("contact-sheet"))) {
        const QString file = parser.value(QStringLiteral("contact-sheet"));
        OptionReader read(parser);
        const auto seed = std::uint32_t(read.number(QStringLiteral("seed"), 1, 0, 4294967295.0));
        if (!read.ok()) {
            err() << "tandem-cli render: " << read.error() << "\n";
            return ExitUsage;
        }
        if (!cv::imwrite(QFile::encodeName(file).toStdString(), renderContactSheet(seed))) {
            err() << "tandem-cli render: " << file << ": cannot be written\n";
            return ExitFailure;
        }
        return ExitOk;
    }
    for (const char* required : {"out", "count", "seed"}) {
        if (!parser.isSet(QString::fromLatin1(required))) {
            err() << "tandem-cli render: --" << required << " is required\n" << usage;
            return ExitUsage;
        }
    }
    if (parser.positionalArguments().size() > 1) {
        err() << "tandem-cli render: unexpected argument '" << parser.positionalArguments().at(1)
              << "'\n";
        return ExitUsage;
    }
    OptionReader read(parser);
    RenderDatasetOptions o;
    o.outDir = parser.value(QStringLiteral("out"));
    o.count = read.integer(QStringLiteral("count"), o.count, 1, 10000000);
    o.seed = std::uint32_t(read.number(QStringLiteral("seed"), 1, 0, 4294967295.0));
    o.leaderFree = read.number(QStringLiteral("leader-free"), 0.0, 0.0, 1.0);
    o.fps = read.number(QStringLiteral("fps"), 15.0, 1.0, 120.0);
    o.sequence = parser.isSet(QStringLiteral("sequence"));
    o.robots = read.integer(QStringLiteral("robots"), 1, 1, CrossingRobots::kMaxRobots);
    const QString trajectory
        = read.choice(QStringLiteral("trajectory"), QStringLiteral("circle"), trajectoryNames());
    o.backgroundsDir = parser.value(QStringLiteral("backgrounds"));
    const QString light
        = read.choice(QStringLiteral("light"), QStringLiteral("normal"), lightConditionNames());
    if (parser.isSet(QStringLiteral("light-level"))) {
        o.light.level = read.number(QStringLiteral("light-level"), 1.0, 0.05, 4.0);
    }
    if (!read.ok()) {
        err() << "tandem-cli render: " << read.error() << "\n";
        return ExitUsage;
    }
    trajectoryFromName(trajectory, &o.trajectory);
    o.light.condition = lightConditionFromName(light).value_or(LightCondition::Normal);
    if (parser.isSet(QStringLiteral("view-classes"))) {
        for (const QString& name : parser.value(QStringLiteral("view-classes")).split(u',')) {
            const ViewClass c = viewClassFromName(name);
            if (c == ViewClass::Unknown && name != QLatin1String("diagonal")) {
                err() << "tandem-cli render: --view-classes: '" << name
                      << "' is not one of fb_extreme, front_back, diagonal, side, side_extreme\n";
                return ExitUsage;
            }
            o.viewClasses.push_back(c);
        }
        if (o.sequence) {
            err() << "tandem-cli render: --view-classes goes with random frames, not --sequence\n";
            return ExitUsage;
        }
    }
    if (o.robots > 1 && !o.sequence) {
        err() << "tandem-cli render: --robots goes with --sequence\n";
        return ExitUsage;
    }
    if (parser.isSet(QStringLiteral("trajectory")) && !o.sequence) {
        err() << "tandem-cli render: --trajectory goes with --sequence\n";
        return ExitUsage;
    }

    const auto start = std::chrono::steady_clock::now();
    QString error;
    ProgressBar bar(QStringLiteral("render"), [](int done, int total) {
        if (done % 100 == 0 || done == total) {
            err() << "rendered " << done << "/" << total << "\n";
            err().flush();
        }
    });
    const bool ok
        = renderDataset(o, &error, [&bar](int done, int total) { bar.update(done, total); });
    bar.finish();
    if (!ok) {
        err() << "tandem-cli render: " << error << "\n";
        return ExitFailure;
    }
    const double seconds
        = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    err() << QStringLiteral("frames=%1 seconds=%2 fps=%3")
                 .arg(o.count)
                 .arg(seconds, 0, 'f', 2)
                 .arg(o.count / seconds, 0, 'f', 1)
          << "\n";
    return ExitOk;
}

} // namespace tandem::cli
