#include "annotation/datasetconvert.h"

#include <cmath>
#include <map>
#include <set>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QTextStream>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include "annotation/datasetimport.h"
#include "video/framesource.h"

namespace tandem {

namespace {

const QString kNoLabel = QStringLiteral("object");

QString labelOf(const ImglabBox& b)
{
    return b.label.isEmpty() ? kNoLabel : b.label;
}

/** The image's size: its attributes, else its header; empty when neither is known. */
cv::Size imageSize(const ImglabImage& image, const QString& datasetPath)
{
    if (image.width > 0 && image.height > 0) {
        return {image.width, image.height};
    }
    return readImageSize(ImglabDataset::resolve(datasetPath, image.file)).value_or(cv::Size());
}

/** One output file name per image, from its stem; two images with one stem are an error. */
bool stems(const ImglabDataset& dataset, QStringList* out, QString* error)
{
    std::map<QString, QString> seen;
    for (const ImglabImage& image : dataset.images) {
        const QString stem = QFileInfo(image.file).completeBaseName();
        const auto [it, fresh] = seen.emplace(stem, image.file);
        if (!fresh) {
            *error = QStringLiteral("images '%1' and '%2' would both be written as '%3'")
                         .arg(it->second, image.file, stem);
            return false;
        }
        out->append(stem);
    }
    return true;
}

bool writeFile(const QString& path, const QByteArray& bytes, QString* error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        *error = QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool makeDir(const QString& dir, QString* error)
{
    if (!QDir().mkpath(dir)) {
        *error = QStringLiteral("%1: cannot be created").arg(dir);
        return false;
    }
    return true;
}

/** The images of @p dir by imageFileSuffixes(), by stem. */
std::map<QString, QString> imagesByStem(const QString& dir)
{
    std::map<QString, QString> out;
    QStringList patterns;
    for (const QString& s : imageFileSuffixes()) {
        patterns << QStringLiteral("*.") + s << QStringLiteral("*.") + s.toUpper();
    }
    const QDir d(dir);
    for (const QString& name : d.entryList(patterns, QDir::Files, QDir::Name)) {
        out.emplace(QFileInfo(name).completeBaseName(), d.filePath(name));
    }
    return out;
}

QString position(const QString& file, const QXmlStreamReader& xml)
{
    return QStringLiteral("%1:%2:%3").arg(file).arg(xml.lineNumber()).arg(xml.columnNumber() + 1);
}

/** One VOC annotation file as a dataset image. */
bool readVocFile(
    const QString& path, const QString& datasetPath, ImglabImage* image, QString* error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1:1:1: cannot be opened: %2").arg(path, file.errorString());
        return false;
    }
    QXmlStreamReader xml(&file);
    QStringList stack;
    QString filename;
    QString imagePath;
    ImglabBox box;
    int coordinates[4] = {0, 0, 0, 0};
    bool haveCoordinate[4] = {false, false, false, false};
    bool sawRoot = false;
    const auto fail = [&](const QString& problem) {
        *error = QStringLiteral("%1: %2").arg(position(path, xml), problem);
        return false;
    };
    while (!xml.atEnd()) {
        const auto token = xml.readNext();
        if (token == QXmlStreamReader::StartElement) {
            const QString name = xml.name().toString();
            if (stack.isEmpty() && name != QLatin1String("annotation")) {
                return fail(
                    QStringLiteral("the root element must be <annotation>, not <%1>").arg(name));
            }
            sawRoot = true;
            stack.push_back(name);
            const QString at = stack.join(QLatin1Char('/'));
            if (at == QLatin1String("annotation/object")) {
                box = ImglabBox{};
                std::fill(std::begin(haveCoordinate), std::end(haveCoordinate), false);
            }
            static const QStringList containers{QStringLiteral("annotation"),
                QStringLiteral("annotation/object"), QStringLiteral("annotation/size"),
                QStringLiteral("annotation/object/bndbox")};
            if (containers.contains(at)) {
                continue;
            }
            static const QStringList leaves{QStringLiteral("annotation/filename"),
                QStringLiteral("annotation/path"), QStringLiteral("annotation/size/width"),
                QStringLiteral("annotation/size/height"), QStringLiteral("annotation/object/name"),
                QStringLiteral("annotation/object/difficult"),
                QStringLiteral("annotation/object/truncated"),
                QStringLiteral("annotation/object/occluded"),
                QStringLiteral("annotation/object/ignore"),
                QStringLiteral("annotation/object/bndbox/xmin"),
                QStringLiteral("annotation/object/bndbox/ymin"),
                QStringLiteral("annotation/object/bndbox/xmax"),
                QStringLiteral("annotation/object/bndbox/ymax")};
            stack.pop_back();
            if (!leaves.contains(at)) {
                xml.skipCurrentElement(); // pose, segmented, source, a person's parts...
                continue;
            }
            const QString text
                = xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
            if (xml.hasError()) {
                break;
            }
            const QString parent = stack.back();
            if (parent == QLatin1String("annotation")) {
                (name == QLatin1String("filename") ? filename : imagePath) = text;
            } else if (parent == QLatin1String("size")) {
                bool ok = false;
                const int v = text.toInt(&ok);
                if (!ok || v < 0) {
                    return fail(QStringLiteral("<%1> '%2' is not a size").arg(name, text));
                }
                (name == QLatin1String("width") ? image->width : image->height) = v;
            } else if (parent == QLatin1String("object")) {
                const auto flag = [&](bool* out) {
                    if (text != QLatin1String("0") && text != QLatin1String("1")) {
                        return fail(QStringLiteral("<%1> '%2' is not 0 or 1").arg(name, text));
                    }
                    *out = text == QLatin1String("1");
                    return true;
                };
                if (name == QLatin1String("name")) {
                    box.label = text == kNoLabel ? QString() : text;
                } else if (name == QLatin1String("difficult") && !flag(&box.difficult)) {
                    return false;
                } else if (name == QLatin1String("truncated") && !flag(&box.truncated)) {
                    return false;
                } else if (name == QLatin1String("occluded") && !flag(&box.occluded)) {
                    return false;
                } else if (name == QLatin1String("ignore") && !flag(&box.ignore)) {
                    return false;
                }
            } else {
                static const char* const names[4] = {"xmin", "ymin", "xmax", "ymax"};
                for (int k = 0; k < 4; ++k) {
                    if (name == QLatin1String(names[k])) {
                        // Some tools write "48.0": whole pixels are what VOC means.
                        bool ok = false;
                        const double v = text.toDouble(&ok);
                        if (!ok || !std::isfinite(v) || std::abs(v) > 1e9) {
                            return fail(
                                QStringLiteral("<%1> '%2' is not a number").arg(name, text));
                        }
                        coordinates[k] = int(std::lround(v));
                        haveCoordinate[k] = true;
                    }
                }
            }
        } else if (token == QXmlStreamReader::EndElement) {
            const QString name = stack.takeLast();
            if (name == QLatin1String("object") && stack.size() == 1) {
                for (int k = 0; k < 4; ++k) {
                    if (!haveCoordinate[k]) {
                        return fail(QStringLiteral("<object> without a complete <bndbox> "
                                                   "(xmin, ymin, xmax, ymax)"));
                    }
                }
                // VOC: 1-based, both corners inside the box.
                const int left = coordinates[0] - 1;
                const int top = coordinates[1] - 1;
                const int width = coordinates[2] - coordinates[0] + 1;
                const int height = coordinates[3] - coordinates[1] + 1;
                if (width < 0 || height < 0) {
                    return fail(QStringLiteral("<bndbox> with xmax < xmin - 1 or ymax < ymin - 1"));
                }
                box.rect = cv::Rect(left, top, width, height);
                image->boxes.push_back(box);
            }
        }
    }
    if (xml.hasError()) {
        return fail(xml.errorString());
    }
    if (!sawRoot) {
        return fail(QStringLiteral("no <annotation> element"));
    }
    if (filename.isEmpty() && imagePath.isEmpty()) {
        return fail(QStringLiteral("no <filename>"));
    }
    // Where the image is: <path>, else the VOC layout's JPEGImages, else beside the XML.
    const QDir here = QFileInfo(path).absoluteDir();
    const QString name = filename.isEmpty() ? QFileInfo(imagePath).fileName() : filename;
    QStringList candidates{
        here.filePath(QStringLiteral("../JPEGImages/") + name), here.filePath(name)};
    if (!imagePath.isEmpty()) {
        candidates.prepend(imagePath);
    }
    QString found = candidates.front(); // when the image is nowhere: <path>, else JPEGImages
    for (const QString& c : candidates) {
        if (QFileInfo::exists(c)) {
            found = c;
            break;
        }
    }
    image->file = datasetRelativePath(datasetPath, QDir::cleanPath(found));
    return true;
}

} // namespace

QString datasetFormatName(DatasetFormat format)
{
    switch (format) {
    case DatasetFormat::Imglab:
        return QStringLiteral("imglab");
    case DatasetFormat::Voc:
        return QStringLiteral("voc");
    case DatasetFormat::Yolo:
        return QStringLiteral("yolo");
    }
    return {};
}

std::optional<DatasetFormat> datasetFormatFromName(const QString& name)
{
    for (const DatasetFormat f : {DatasetFormat::Imglab, DatasetFormat::Voc, DatasetFormat::Yolo}) {
        if (name.compare(datasetFormatName(f), Qt::CaseInsensitive) == 0) {
            return f;
        }
    }
    return std::nullopt;
}

std::optional<DatasetFormat> detectDatasetFormat(const QString& path)
{
    const QFileInfo info(path);
    if (info.isFile()) {
        return DatasetFormat::Imglab;
    }
    if (!info.isDir()) {
        return std::nullopt;
    }
    const QDir dir(path);
    if (dir.exists(QStringLiteral("classes.txt"))) {
        return DatasetFormat::Yolo;
    }
    const QDir annotations = dir.exists(QStringLiteral("Annotations"))
        ? QDir(dir.filePath(QStringLiteral("Annotations")))
        : dir;
    for (const QString& name :
        annotations.entryList({QStringLiteral("*.xml")}, QDir::Files, QDir::Name)) {
        QFile f(annotations.filePath(name));
        if (f.open(QIODevice::ReadOnly) && f.read(4096).contains("<annotation")) {
            return DatasetFormat::Voc;
        }
    }
    return std::nullopt;
}

bool exportVoc(const ImglabDataset& dataset, const QString& datasetPath, const QString& outDir,
    ConvertReport* report, QString* error)
{
    QStringList names;
    if (!stems(dataset, &names, error) || !makeDir(outDir, error)) {
        return false;
    }
    *report = ConvertReport{};
    for (size_t i = 0; i < dataset.images.size(); ++i) {
        const ImglabImage& image = dataset.images[i];
        const QString absolute = ImglabDataset::resolve(datasetPath, image.file);
        const cv::Size size = imageSize(image, datasetPath);
        QByteArray bytes;
        QXmlStreamWriter xml(&bytes);
        xml.setAutoFormatting(true);
        xml.setAutoFormattingIndent(2);
        xml.writeStartElement(QStringLiteral("annotation"));
        xml.writeTextElement(QStringLiteral("folder"), QFileInfo(absolute).absoluteDir().dirName());
        xml.writeTextElement(QStringLiteral("filename"), QFileInfo(image.file).fileName());
        xml.writeTextElement(QStringLiteral("path"), QFileInfo(absolute).absoluteFilePath());
        xml.writeStartElement(QStringLiteral("source"));
        xml.writeTextElement(QStringLiteral("database"),
            dataset.name.isEmpty() ? QStringLiteral("Tandem") : dataset.name);
        xml.writeEndElement();
        xml.writeStartElement(QStringLiteral("size"));
        xml.writeTextElement(QStringLiteral("width"), QString::number(size.width));
        xml.writeTextElement(QStringLiteral("height"), QString::number(size.height));
        xml.writeTextElement(QStringLiteral("depth"), QStringLiteral("3"));
        xml.writeEndElement();
        xml.writeTextElement(QStringLiteral("segmented"), QStringLiteral("0"));
        for (const ImglabBox& b : image.boxes) {
            xml.writeStartElement(QStringLiteral("object"));
            xml.writeTextElement(QStringLiteral("name"), labelOf(b));
            xml.writeTextElement(QStringLiteral("pose"), QStringLiteral("Unspecified"));
            xml.writeTextElement(QStringLiteral("truncated"), QString::number(int(b.truncated)));
            xml.writeTextElement(QStringLiteral("difficult"), QString::number(int(b.difficult)));
            xml.writeTextElement(QStringLiteral("occluded"), QString::number(int(b.occluded)));
            if (b.ignore) {
                xml.writeTextElement(QStringLiteral("ignore"), QStringLiteral("1"));
            }
            xml.writeStartElement(QStringLiteral("bndbox"));
            xml.writeTextElement(QStringLiteral("xmin"), QString::number(b.rect.x + 1));
            xml.writeTextElement(QStringLiteral("ymin"), QString::number(b.rect.y + 1));
            xml.writeTextElement(QStringLiteral("xmax"), QString::number(b.rect.x + b.rect.width));
            xml.writeTextElement(QStringLiteral("ymax"), QString::number(b.rect.y + b.rect.height));
            xml.writeEndElement();
            xml.writeEndElement();
            ++report->boxes;
        }
        xml.writeEndElement();
        bytes += '\n';
        if (!writeFile(
                QDir(outDir).filePath(names[int(i)] + QStringLiteral(".xml")), bytes, error)) {
            return false;
        }
        ++report->images;
    }
    return true;
}

std::optional<ImglabDataset> importVoc(
    const QString& dir, const QString& datasetPath, ConvertReport* report, QString* error)
{
    QDir annotations(dir);
    if (annotations.exists(QStringLiteral("Annotations"))) {
        annotations.setPath(annotations.filePath(QStringLiteral("Annotations")));
    }
    if (!annotations.exists()) {
        *error = QStringLiteral("%1: no such folder").arg(dir);
        return std::nullopt;
    }
    *report = ConvertReport{};
    ImglabDataset dataset;
    dataset.name = QFileInfo(dir).fileName();
    dataset.comment = QStringLiteral("imported from Pascal VOC %1").arg(QDir(dir).absolutePath());
    const QStringList files
        = annotations.entryList({QStringLiteral("*.xml")}, QDir::Files, QDir::Name);
    if (files.isEmpty()) {
        *error = QStringLiteral("%1: no VOC annotation (*.xml)").arg(annotations.path());
        return std::nullopt;
    }
    for (const QString& name : files) {
        ImglabImage image;
        if (!readVocFile(annotations.filePath(name), datasetPath, &image, error)) {
            return std::nullopt;
        }
        report->boxes += int(image.boxes.size());
        dataset.images.push_back(std::move(image));
    }
    report->images = int(dataset.images.size());
    return dataset;
}

bool exportYolo(const ImglabDataset& dataset, const QString& datasetPath, const QString& outDir,
    ConvertReport* report, QString* error)
{
    QStringList names;
    if (!stems(dataset, &names, error) || !makeDir(outDir, error)) {
        return false;
    }
    *report = ConvertReport{};
    std::map<QString, int> classIndex;
    QByteArray list;
    for (size_t i = 0; i < dataset.images.size(); ++i) {
        const ImglabImage& image = dataset.images[i];
        const cv::Size size = imageSize(image, datasetPath);
        if (size.width <= 0 || size.height <= 0) {
            *error = QStringLiteral("%1: the image's size is unknown (no width/height in the "
                                    "dataset, and the image cannot be read)")
                         .arg(ImglabDataset::resolve(datasetPath, image.file));
            return false;
        }
        QByteArray lines;
        for (const ImglabBox& b : image.boxes) {
            if (b.ignore) {
                ++report->boxesLeftOut;
                continue;
            }
            const auto [it, fresh] = classIndex.emplace(labelOf(b), int(classIndex.size()));
            if (fresh) {
                report->classes.append(labelOf(b));
            }
            const double w = size.width;
            const double h = size.height;
            lines += QByteArray::number(it->second) + ' '
                + QByteArray::number((b.rect.x + b.rect.width / 2.0) / w, 'f', 6) + ' '
                + QByteArray::number((b.rect.y + b.rect.height / 2.0) / h, 'f', 6) + ' '
                + QByteArray::number(b.rect.width / w, 'f', 6) + ' '
                + QByteArray::number(b.rect.height / h, 'f', 6) + '\n';
            ++report->boxes;
        }
        if (!writeFile(
                QDir(outDir).filePath(names[int(i)] + QStringLiteral(".txt")), lines, error)) {
            return false;
        }
        list += QFileInfo(ImglabDataset::resolve(datasetPath, image.file))
                    .absoluteFilePath()
                    .toUtf8()
            + '\n';
        ++report->images;
    }
    const QByteArray classes = report->classes.join(QLatin1Char('\n')).toUtf8()
        + (report->classes.isEmpty() ? "" : "\n");
    return writeFile(QDir(outDir).filePath(QStringLiteral("classes.txt")), classes, error)
        && writeFile(QDir(outDir).filePath(QStringLiteral("images.txt")), list, error);
}

std::optional<ImglabDataset> importYolo(
    const QString& dirPath, const QString& datasetPath, ConvertReport* report, QString* error)
{
    const QDir dir(dirPath);
    QFile classesFile(dir.filePath(QStringLiteral("classes.txt")));
    if (!classesFile.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot be opened: %2")
                     .arg(classesFile.fileName(), classesFile.errorString());
        return std::nullopt;
    }
    *report = ConvertReport{};
    for (const QByteArray& line : classesFile.readAll().split('\n')) {
        const QString name = QString::fromUtf8(line).trimmed();
        if (!name.isEmpty()) {
            report->classes.append(name);
        }
    }
    // The images: images.txt when it is there, else images beside the txt files or in ../images.
    std::vector<QString> images;
    QFile listFile(dir.filePath(QStringLiteral("images.txt")));
    if (listFile.open(QIODevice::ReadOnly)) {
        for (const QByteArray& line : listFile.readAll().split('\n')) {
            const QString path = QString::fromUtf8(line).trimmed();
            if (!path.isEmpty()) {
                images.push_back(QFileInfo(path).isAbsolute() ? path : dir.filePath(path));
            }
        }
    } else {
        auto byStem = imagesByStem(dirPath);
        for (const auto& [stem, path] : imagesByStem(dir.filePath(QStringLiteral("../images")))) {
            byStem.emplace(stem, path);
        }
        for (const auto& [stem, path] : byStem) {
            if (dir.exists(stem + QStringLiteral(".txt"))) {
                images.push_back(path);
            }
        }
    }
    if (images.empty()) {
        *error = QStringLiteral("%1: no image with a YOLO txt (images.txt, or images beside the "
                                "txt files or in ../images)")
                     .arg(dirPath);
        return std::nullopt;
    }
    ImglabDataset dataset;
    dataset.name = QFileInfo(dirPath).fileName();
    dataset.comment = QStringLiteral("imported from YOLO %1").arg(dir.absolutePath());
    for (const QString& path : images) {
        ImglabImage image;
        image.file = datasetRelativePath(datasetPath, QDir::cleanPath(path));
        const QString txt
            = dir.filePath(QFileInfo(path).completeBaseName() + QStringLiteral(".txt"));
        QFile f(txt);
        if (!f.open(QIODevice::ReadOnly)) {
            *error = QStringLiteral("%1: cannot be opened: %2").arg(txt, f.errorString());
            return std::nullopt;
        }
        const auto size = readImageSize(path);
        if (!size) {
            *error = QStringLiteral("%1: not an image that can be read (YOLO needs its size)")
                         .arg(path);
            return std::nullopt;
        }
        image.width = size->width;
        image.height = size->height;
        int lineNumber = 0;
        for (const QByteArray& raw : f.readAll().split('\n')) {
            ++lineNumber;
            const QString line = QString::fromUtf8(raw).trimmed();
            if (line.isEmpty()) {
                continue;
            }
            const QStringList fields = line.split(QLatin1Char(' '), Qt::SkipEmptyParts);
            const auto fail = [&](const QString& problem) {
                *error = QStringLiteral("%1:%2: %3").arg(txt).arg(lineNumber).arg(problem);
                return std::nullopt;
            };
            if (fields.size() != 5) {
                return fail(
                    QStringLiteral("%1 fields, not 5 (class cx cy w h)").arg(fields.size()));
            }
            bool ok = false;
            const int cls = fields[0].toInt(&ok);
            if (!ok || cls < 0 || cls >= report->classes.size()) {
                return fail(QStringLiteral("class '%1' is not one of classes.txt's 0..%2")
                                .arg(fields[0])
                                .arg(report->classes.size() - 1));
            }
            double v[4];
            for (int k = 0; k < 4; ++k) {
                v[k] = fields[k + 1].toDouble(&ok);
                if (!ok || !std::isfinite(v[k]) || std::abs(v[k]) > 1e6) {
                    return fail(QStringLiteral("'%1' is not a number").arg(fields[k + 1]));
                }
            }
            if (v[2] < 0 || v[3] < 0) {
                return fail(QStringLiteral("a negative width or height"));
            }
            ImglabBox b;
            const double W = size->width;
            const double H = size->height;
            b.rect = cv::Rect(int(std::lround((v[0] - v[2] / 2) * W)),
                int(std::lround((v[1] - v[3] / 2) * H)), int(std::lround(v[2] * W)),
                int(std::lround(v[3] * H)));
            b.label = report->classes[cls] == kNoLabel ? QString() : report->classes[cls];
            image.boxes.push_back(std::move(b));
            ++report->boxes;
        }
        dataset.images.push_back(std::move(image));
    }
    report->images = int(dataset.images.size());
    return dataset;
}

std::optional<ImglabDataset> readDataset(const QString& path, DatasetFormat format,
    const QString& datasetPath, ConvertReport* report, QString* error)
{
    switch (format) {
    case DatasetFormat::Voc:
        return importVoc(path, datasetPath, report, error);
    case DatasetFormat::Yolo:
        return importYolo(path, datasetPath, report, error);
    case DatasetFormat::Imglab:
        break;
    }
    auto dataset = ImglabDataset::load(path, error);
    if (!dataset) {
        return std::nullopt;
    }
    *report = ConvertReport{};
    report->images = int(dataset->images.size());
    // Files relative to the source's folder become relative to the target's.
    for (ImglabImage& image : dataset->images) {
        if (!QFileInfo(image.file).isAbsolute()) {
            image.file = datasetRelativePath(datasetPath, ImglabDataset::resolve(path, image.file));
        }
        report->boxes += int(image.boxes.size());
    }
    return dataset;
}

} // namespace tandem
