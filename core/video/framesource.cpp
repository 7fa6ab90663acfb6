#include "video/framesource.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <QUrl>

#include "video/imagefoldersource.h"
#include "video/replaysource.h"
#include "video/threadedcapture.h"
#include "video/videocapturesource.h"

namespace tandem {

QStringList imageFileSuffixes()
{
    return {QStringLiteral("png"), QStringLiteral("jpg"), QStringLiteral("jpeg"),
        QStringLiteral("bmp"), QStringLiteral("tif"), QStringLiteral("tiff"), QStringLiteral("pgm"),
        QStringLiteral("ppm"), QStringLiteral("pnm"), QStringLiteral("webp")};
}

std::unique_ptr<FrameSource> openFrameSource(const QString& input, QString* error)
{
    static const QRegularExpression camera(QStringLiteral("^(?:camera:|/dev/video)(\\d+)$"));
    if (const auto match = camera.match(input); match.hasMatch()) {
        auto source = std::make_unique<VideoCaptureSource>(match.captured(1).toInt());
        if (!source->isOpen()) {
            *error = source->errorString();
            return nullptr;
        }
        return std::make_unique<ThreadedCapture>(std::move(source));
    }
    if (input.contains(QLatin1String("://"))) {
        const QUrl url(input);
        if (!url.isValid() || url.host().isEmpty()) {
            *error = QStringLiteral("stream URL '%1': not a valid URL").arg(input);
            return nullptr;
        }
        auto source = std::make_unique<VideoCaptureSource>(input);
        if (!source->isOpen()) {
            *error = source->errorString();
            return nullptr;
        }
        // A live stream: its own thread, newest frame wins.
        return std::make_unique<ThreadedCapture>(std::move(source));
    }

    const QFileInfo file(input);
    if (!file.exists()) {
        *error = QStringLiteral("input '%1': no such file or folder").arg(input);
        return nullptr;
    }
    if (!file.isReadable()) {
        *error = QStringLiteral("input '%1': not readable (permissions)").arg(input);
        return nullptr;
    }
    if (file.isDir()) {
        if (ReplaySource::isSessionFolder(input)) {
            return ReplaySource::open(input, error);
        }
        auto source = ImageFolderSource::fromDirectory(input, error);
        return source;
    }
    if (imageFileSuffixes().contains(file.suffix().toLower())) {
        return std::make_unique<ImageFolderSource>(QStringList{input}, input);
    }
    auto source = std::make_unique<VideoCaptureSource>(input);
    if (!source->isOpen()) {
        *error = source->errorString();
        return nullptr;
    }
    return source;
}

} // namespace tandem
