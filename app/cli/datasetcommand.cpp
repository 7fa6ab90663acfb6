#include "datasetcommand.h"

#include <algorithm>
#include <limits>
#include <map>

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

#include "annotation/datasetconvert.h"
#include "annotation/datasetimport.h"
#include "annotation/imglabdataset.h"
#include "cliutil.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli dataset check FILE [--images]\n"
      "       tandem-cli dataset stats FILE\n"
      "       tandem-cli dataset convert --in A --out B [--to imglab|voc|yolo]\n"
      "       tandem-cli dataset from-video VIDEO --out DIR [--every N] [--max-frames N]\n"
      "       tandem-cli dataset from-images DIR --out FILE\n";

QCommandLineOption helpOption()
{
    return {QStringLiteral("help"), QStringLiteral("Show this help.")};
}

/** The one positional argument after `dataset SUBCOMMAND`, or an error printed. */
std::optional<QString> onePath(const QCommandLineParser& parser, const char* what)
{
    const QStringList positional = parser.positionalArguments().mid(2);
    if (positional.size() != 1) {
        err() << "tandem-cli dataset: " << (positional.isEmpty() ? "missing " : "one ") << what
              << (positional.isEmpty() ? "" : " only") << "\n"
              << usage;
        return std::nullopt;
    }
    return positional[0];
}

int runCheck(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions(
        {{QStringLiteral("images"), QStringLiteral("Also check that every image file exists.")},
            helpOption()});
    if (const auto done = parseCommandLine(parser, arguments, "dataset check", usage)) {
        return *done;
    }
    const auto path = onePath(parser, "FILE");
    if (!path) {
        return ExitUsage;
    }
    QStringList errors;
    QStringList positions;
    const auto dataset = ImglabDataset::check(*path, &errors, &positions);
    int missing = 0;
    if (dataset && parser.isSet(QStringLiteral("images"))) {
        for (size_t i = 0; i < dataset->images.size(); ++i) {
            const QString file = ImglabDataset::resolve(*path, dataset->images[i].file);
            if (!QFileInfo(file).isFile()) {
                errors.append(QStringLiteral("%1:%2: image file '%3' does not exist")
                                  .arg(*path, positions.value(int(i)), file));
                ++missing;
            }
        }
    }
    if (!errors.isEmpty()) {
        for (const QString& e : errors) {
            err() << e << "\n";
        }
        return ExitFailure;
    }
    int boxes = 0;
    int ignored = 0;
    for (const ImglabImage& image : dataset->images) {
        boxes += int(image.boxes.size());
        ignored += int(std::count_if(
            image.boxes.begin(), image.boxes.end(), [](const ImglabBox& b) { return b.ignore; }));
    }
    out() << *path << ": ok, " << dataset->images.size() << " images, " << boxes << " boxes ("
          << ignored << " ignored)"
          << (parser.isSet(QStringLiteral("images")) ? ", every image file exists" : "") << "\n";
    return ExitOk;
}

struct Range
{
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    void add(double v)
    {
        min = std::min(min, v);
        max = std::max(max, v);
    }
    QString text(int decimals) const
    {
        if (min > max) {
            return QStringLiteral("min=- max=-");
        }
        return QStringLiteral("min=%1 max=%2")
            .arg(min, 0, 'f', decimals)
            .arg(max, 0, 'f', decimals);
    }
};

int runStats(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({helpOption()});
    if (const auto done = parseCommandLine(parser, arguments, "dataset stats", usage)) {
        return *done;
    }
    const auto path = onePath(parser, "FILE");
    if (!path) {
        return ExitUsage;
    }
    QString error;
    const auto dataset = ImglabDataset::load(*path, &error);
    if (!dataset) {
        err() << error << "\n";
        return ExitFailure;
    }
    struct Count
    {
        int boxes = 0;
        int ignored = 0;
    };
    std::map<QString, Count> labels;
    Count all;
    int empty = 0;
    Range width;
    Range height;
    Range aspect;
    for (const ImglabImage& image : dataset->images) {
        empty += image.boxes.empty() ? 1 : 0;
        for (const ImglabBox& b : image.boxes) {
            Count& c = labels[b.label];
            ++c.boxes;
            ++all.boxes;
            c.ignored += b.ignore ? 1 : 0;
            all.ignored += b.ignore ? 1 : 0;
            width.add(b.rect.width);
            height.add(b.rect.height);
            if (b.rect.height > 0) {
                aspect.add(double(b.rect.width) / b.rect.height);
            }
        }
    }
    out() << "images=" << dataset->images.size() << " boxes=" << all.boxes
          << " ignored=" << all.ignored << " images_without_boxes=" << empty
          << " labels=" << labels.size() << "\n";
    for (const auto& [label, c] : labels) {
        out() << "label=" << (label.isEmpty() ? QStringLiteral("(none)") : label)
              << " boxes=" << c.boxes << " ignored=" << c.ignored << "\n";
    }
    out() << "box_width " << width.text(0) << "\n"
          << "box_height " << height.text(0) << "\n"
          << "box_aspect " << aspect.text(3) << "\n";
    return ExitOk;
}

int runConvert(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("in"),
            QStringLiteral("An imglab XML file, a VOC folder or a YOLO folder (detected)."),
            QStringLiteral("A")},
        {QStringLiteral("out"),
            QStringLiteral("The imglab XML file or the VOC/YOLO folder to write."),
            QStringLiteral("B")},
        {QStringLiteral("to"),
            QStringLiteral("imglab, voc or yolo; by default imglab when B ends in .xml, else "
                           "B's form when it exists."),
            QStringLiteral("FORMAT")},
        helpOption(),
    });
    if (const auto done = parseCommandLine(parser, arguments, "dataset convert", usage)) {
        return *done;
    }
    if (!parser.isSet(QStringLiteral("in")) || !parser.isSet(QStringLiteral("out"))
        || parser.positionalArguments().size() > 2) {
        err() << "tandem-cli dataset convert: --in and --out are needed\n" << usage;
        return ExitUsage;
    }
    const QString in = parser.value(QStringLiteral("in"));
    const QString outPath = parser.value(QStringLiteral("out"));
    OptionReader read(parser);
    const QString to = read.choice(QStringLiteral("to"), {},
        {QStringLiteral("imglab"), QStringLiteral("voc"), QStringLiteral("yolo")});
    if (!read.ok()) {
        err() << "tandem-cli dataset convert: " << read.error() << "\n";
        return ExitUsage;
    }
    const auto from = detectDatasetFormat(in);
    if (!from) {
        err() << "tandem-cli dataset convert: " << in
              << ": not an imglab file, a VOC folder (*.xml <annotation>) or a YOLO folder "
                 "(classes.txt)\n";
        return ExitFailure;
    }
    std::optional<DatasetFormat> target = datasetFormatFromName(to);
    if (!target) {
        target = outPath.endsWith(QLatin1String(".xml"), Qt::CaseInsensitive)
            ? std::optional(DatasetFormat::Imglab)
            : detectDatasetFormat(outPath);
    }
    if (!target) {
        err() << "tandem-cli dataset convert: say --to imglab|voc|yolo for " << outPath << "\n";
        return ExitUsage;
    }
    if (QFileInfo(in).absoluteFilePath() == QFileInfo(outPath).absoluteFilePath()) {
        err() << "tandem-cli dataset convert: --in and --out are the same\n";
        return ExitUsage;
    }
    // The relative image paths of the dataset in between: the target's when it is a file, the
    // source's when that is one, else a file inside the target folder.
    const QString datasetPath = *target == DatasetFormat::Imglab ? outPath
        : *from == DatasetFormat::Imglab                         ? in
                                         : QDir(outPath).filePath(QStringLiteral("dataset.xml"));
    ConvertReport report;
    QString error;
    const auto dataset = readDataset(in, *from, datasetPath, &report, &error);
    if (!dataset) {
        err() << error << "\n";
        return ExitFailure;
    }
    bool ok = false;
    switch (*target) {
    case DatasetFormat::Imglab:
        ok = dataset->save(outPath, &error);
        report.images = int(dataset->images.size());
        break;
    case DatasetFormat::Voc:
        ok = exportVoc(*dataset, datasetPath, outPath, &report, &error);
        break;
    case DatasetFormat::Yolo:
        ok = exportYolo(*dataset, datasetPath, outPath, &report, &error);
        break;
    }
    if (!ok) {
        err() << error << "\n";
        return ExitFailure;
    }
    out() << "converted " << in << " (" << datasetFormatName(*from) << ") to " << outPath << " ("
          << datasetFormatName(*target) << "): " << report.images << " images, " << report.boxes
          << " boxes";
    if (report.boxesLeftOut > 0) {
        out() << ", " << report.boxesLeftOut << " ignored boxes left out";
    }
    if (*target == DatasetFormat::Yolo) {
        out() << ", classes " << report.classes.join(QLatin1Char(','));
    }
    out() << "\n";
    return ExitOk;
}

int runFromVideo(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("out"), QStringLiteral("The folder for dataset.xml and frames/NNNNNN.png."),
            QStringLiteral("DIR")},
        {QStringLiteral("every"), QStringLiteral("Keep every Nth frame (1)."), QStringLiteral("N")},
        {QStringLiteral("max-frames"), QStringLiteral("Keep at most N frames (all)."),
            QStringLiteral("N")},
        helpOption(),
    });
    if (const auto done = parseCommandLine(parser, arguments, "dataset from-video", usage)) {
        return *done;
    }
    const auto video = onePath(parser, "VIDEO");
    if (!video) {
        return ExitUsage;
    }
    if (!parser.isSet(QStringLiteral("out"))) {
        err() << "tandem-cli dataset from-video: --out DIR is needed\n" << usage;
        return ExitUsage;
    }
    OptionReader read(parser);
    VideoImportOptions o;
    o.every = read.integer(QStringLiteral("every"), 1, 1, 1000000);
    o.maxFrames = read.integer(QStringLiteral("max-frames"), 0, 1, 100000000);
    if (!read.ok()) {
        err() << "tandem-cli dataset from-video: " << read.error() << "\n";
        return ExitUsage;
    }
    const QString dir = parser.value(QStringLiteral("out"));
    QString error;
    const auto dataset = datasetFromVideo(*video, dir, o, &error);
    const QString path = videoDatasetPath(dir);
    if (!dataset || !dataset->save(path, &error)) {
        err() << error << "\n";
        return ExitFailure;
    }
    const ImglabImage& first = dataset->images.front();
    out() << path << ": " << dataset->images.size() << " frames of " << *video << " (every "
          << o.every << "), " << first.width << "x" << first.height << ", in "
          << QDir(dir).filePath(QStringLiteral("frames")) << "\n";
    return ExitOk;
}

int runFromImages(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("out"), QStringLiteral("The imglab XML file to write."),
            QStringLiteral("FILE")},
        helpOption(),
    });
    if (const auto done = parseCommandLine(parser, arguments, "dataset from-images", usage)) {
        return *done;
    }
    const auto dir = onePath(parser, "DIR");
    if (!dir) {
        return ExitUsage;
    }
    if (!parser.isSet(QStringLiteral("out"))) {
        err() << "tandem-cli dataset from-images: --out FILE is needed\n" << usage;
        return ExitUsage;
    }
    const QString path = parser.value(QStringLiteral("out"));
    QString error;
    const auto dataset = datasetFromImageFolder(*dir, path, &error);
    if (!dataset || !dataset->save(path, &error)) {
        err() << error << "\n";
        return ExitFailure;
    }
    out() << path << ": " << dataset->images.size() << " images of " << *dir << "\n";
    return ExitOk;
}

} // namespace

int runDataset(const QStringList& arguments)
{
    const QString sub = arguments.value(2);
    if (sub == QLatin1String("check")) {
        return runCheck(arguments);
    }
    if (sub == QLatin1String("stats")) {
        return runStats(arguments);
    }
    if (sub == QLatin1String("convert")) {
        return runConvert(arguments);
    }
    if (sub == QLatin1String("from-video")) {
        return runFromVideo(arguments);
    }
    if (sub == QLatin1String("from-images")) {
        return runFromImages(arguments);
    }
    if (sub == QLatin1String("--help") || sub == QLatin1String("help")) {
        out() << usage;
        return ExitOk;
    }
    err() << "tandem-cli dataset: "
          << (sub.isEmpty() ? QStringLiteral("missing what to do")
                            : QStringLiteral("unknown '%1'").arg(sub))
          << "\n"
          << usage;
    return ExitUsage;
}

} // namespace tandem::cli
