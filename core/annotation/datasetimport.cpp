#include "annotation/datasetimport.h"

#include <cstdlib>

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "video/framesource.h"
#include "video/imagefoldersource.h"
#include "video/videocapturesource.h"

namespace tandem {

namespace {

quint32 bigEndian(const uchar* p, int bytes)
{
    quint32 v = 0;
    for (int i = 0; i < bytes; ++i) {
        v = (v << 8) | p[i];
    }
    return v;
}

qint32 littleEndian32(const uchar* p)
{
    return qint32(quint32(p[0]) | quint32(p[1]) << 8 | quint32(p[2]) << 16 | quint32(p[3]) << 24);
}

std::optional<cv::Size> jpegSize(QFile& file)
{
    // Markers after SOI until a start-of-frame: SOFn holds height then width.
    file.seek(2);
    for (int guard = 0; guard < 10000; ++guard) {
        uchar marker[2];
        if (file.read(reinterpret_cast<char*>(marker), 2) != 2 || marker[0] != 0xFF) {
            return std::nullopt;
        }
        while (marker[1] == 0xFF) { // fill bytes
            if (!file.getChar(reinterpret_cast<char*>(&marker[1]))) {
                return std::nullopt;
            }
        }
        const uchar m = marker[1];
        if (m == 0xD8 || (m >= 0xD0 && m <= 0xD7) || m == 0x01) {
            continue; // no length
        }
        uchar length[2];
        if (file.read(reinterpret_cast<char*>(length), 2) != 2) {
            return std::nullopt;
        }
        const int segment = int(bigEndian(length, 2));
        const bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
        if (sof) {
            uchar frame[5];
            if (segment < 7 || file.read(reinterpret_cast<char*>(frame), 5) != 5) {
                return std::nullopt;
            }
            return cv::Size(int(bigEndian(frame + 3, 2)), int(bigEndian(frame + 1, 2)));
        }
        if (segment < 2 || !file.seek(file.pos() + segment - 2)) {
            return std::nullopt;
        }
    }
    return std::nullopt;
}

std::optional<cv::Size> pnmSize(const QByteArray& head)
{
    // "P6 # comment\n 640 480 255": the two numbers after the magic, comments skipped.
    int numbers[2];
    int found = 0;
    qsizetype i = 2;
    while (found < 2 && i < head.size()) {
        const char c = head[i];
        if (c == '#') {
            while (i < head.size() && head[i] != '\n') {
                ++i;
            }
        } else if (c >= '0' && c <= '9') {
            long v = 0;
            while (i < head.size() && head[i] >= '0' && head[i] <= '9' && v < 1000000000) {
                v = v * 10 + (head[i] - '0');
                ++i;
            }
            numbers[found++] = int(v);
            continue;
        } else if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
            return std::nullopt;
        }
        ++i;
    }
    if (found < 2) {
        return std::nullopt;
    }
    return cv::Size(numbers[0], numbers[1]);
}

std::optional<cv::Size> headerSize(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return std::nullopt;
    }
    const QByteArray head = file.read(512);
    const auto* p = reinterpret_cast<const uchar*>(head.constData());
    if (head.size() >= 24 && head.startsWith("\x89PNG\r\n\x1a\n") && head.mid(12, 4) == "IHDR") {
        return cv::Size(int(bigEndian(p + 16, 4)), int(bigEndian(p + 20, 4)));
    }
    if (head.size() >= 4 && p[0] == 0xFF && p[1] == 0xD8) {
        return jpegSize(file);
    }
    if (head.size() >= 26 && head.startsWith("BM")) {
        return cv::Size(std::abs(littleEndian32(p + 18)), std::abs(littleEndian32(p + 22)));
    }
    if (head.size() >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6') {
        return pnmSize(head);
    }
    return std::nullopt;
}

} // namespace

bool writeImageFile(const QString& path, const cv::Mat& image, QString* error)
{
    const QString temporary = path + QStringLiteral(".part.png");
    if (!cv::imwrite(QFile::encodeName(temporary).toStdString(), image)) {
        *error = QStringLiteral("%1: cannot be written").arg(temporary);
        return false;
    }
    QFile::remove(path);
    if (!QFile::rename(temporary, path)) {
        *error = QStringLiteral("%1: cannot be renamed to %2").arg(temporary, path);
        return false;
    }
    return true;
}

std::optional<cv::Size> readImageSize(const QString& path)
{
    if (const auto size = headerSize(path); size && size->width > 0 && size->height > 0) {
        return size;
    }
    const cv::Mat image = cv::imread(QFile::encodeName(path).toStdString(), cv::IMREAD_UNCHANGED);
    if (image.empty()) {
        return std::nullopt;
    }
    return image.size();
}

QString datasetRelativePath(const QString& datasetPath, const QString& file)
{
    const QDir base = QFileInfo(datasetPath).absoluteDir();
    const QString absolute = QFileInfo(file).absoluteFilePath();
    const QString relative = base.relativeFilePath(absolute);
    // Up to two levels up stays relative (a dataset beside its frames); further is absolute.
    return relative.startsWith(QLatin1String("../../../")) ? absolute : relative;
}

std::optional<ImglabDataset> datasetFromImageFolder(
    const QString& folder, const QString& datasetPath, QString* error)
{
    const auto source = ImageFolderSource::fromDirectory(folder, error);
    if (!source) {
        return std::nullopt;
    }
    ImglabDataset dataset;
    dataset.name = QFileInfo(folder).fileName();
    dataset.comment = QStringLiteral("images of %1").arg(QDir(folder).absolutePath());
    for (const QString& file : source->files()) {
        ImglabImage image;
        image.file = datasetRelativePath(datasetPath, file);
        if (const auto size = readImageSize(file)) {
            image.width = size->width;
            image.height = size->height;
        }
        dataset.images.push_back(std::move(image));
    }
    return dataset;
}

QString videoDatasetPath(const QString& outDir)
{
    return QDir(outDir).filePath(QStringLiteral("dataset.xml"));
}

std::optional<ImglabDataset> datasetFromVideo(const QString& video, const QString& outDir,
    const VideoImportOptions& options, QString* error, const std::function<bool(int)>& progress)
{
    if (!QFileInfo(video).isFile()) {
        *error = QStringLiteral("%1: no such video file").arg(video);
        return std::nullopt;
    }
    VideoCaptureSource source(video);
    if (!source.isOpen()) {
        *error = source.errorString().isEmpty()
            ? QStringLiteral("%1: cannot be opened as a video").arg(video)
            : source.errorString();
        return std::nullopt;
    }
    const QDir out(outDir);
    if (!out.mkpath(QStringLiteral("frames"))) {
        *error
            = QStringLiteral("%1: cannot be created").arg(out.filePath(QStringLiteral("frames")));
        return std::nullopt;
    }
    const int every = std::max(1, options.every);
    ImglabDataset dataset;
    dataset.name = QFileInfo(video).completeBaseName();
    dataset.comment
        = QStringLiteral("frames of %1, every %2").arg(QFileInfo(video).fileName()).arg(every);
    Frame frame;
    for (int index = 0; source.read(frame); ++index) {
        if (index % every != 0) {
            continue;
        }
        ImglabImage image;
        image.file = QStringLiteral("frames/%1.png").arg(index, 6, 10, QLatin1Char('0'));
        image.width = frame.image.cols;
        image.height = frame.image.rows;
        if (!writeImageFile(out.filePath(image.file), frame.image, error)) {
            return std::nullopt;
        }
        dataset.images.push_back(std::move(image));
        const int kept = int(dataset.images.size());
        if ((progress && !progress(kept)) || (options.maxFrames > 0 && kept >= options.maxFrames)) {
            break;
        }
    }
    if (!source.errorString().isEmpty()) {
        *error = source.errorString();
        return std::nullopt;
    }
    if (dataset.images.empty()) {
        *error = QStringLiteral("%1: no frame could be read").arg(video);
        return std::nullopt;
    }
    return dataset;
}

} // namespace tandem
