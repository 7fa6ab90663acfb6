#include "video/imagefoldersource.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace tandem {

ImageFolderSource::ImageFolderSource(QStringList files, QString description)
    : m_files(std::move(files))
    , m_description(std::move(description))
{ }

std::unique_ptr<ImageFolderSource> ImageFolderSource::fromDirectory(
    const QString& dirPath, QString* error)
{
    const QDir dir(dirPath);
    if (!dir.exists() || !dir.isReadable()) {
        *error = QStringLiteral("folder '%1': cannot be read").arg(dirPath);
        return nullptr;
    }
    QStringList patterns;
    for (const QString& suffix : imageFileSuffixes()) {
        patterns << QStringLiteral("*.") + suffix << QStringLiteral("*.") + suffix.toUpper();
    }
    const QStringList names = dir.entryList(patterns, QDir::Files, QDir::Name);
    if (names.isEmpty()) {
        *error = QStringLiteral("folder '%1': holds no image (%2)")
                     .arg(dirPath, imageFileSuffixes().join(QStringLiteral(", ")));
        return nullptr;
    }
    QStringList files;
    for (const QString& name : names) {
        files << dir.filePath(name);
    }
    return std::make_unique<ImageFolderSource>(files, dirPath);
}

bool ImageFolderSource::read(Frame& frame)
{
    if (m_next >= m_files.size() || !m_error.isEmpty()) {
        return false;
    }
    const QString& path = m_files[m_next];
    cv::Mat image;
    try {
        image = cv::imread(QFile::encodeName(path).toStdString(), cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
        m_error = QStringLiteral("image '%1': %2").arg(path, QString::fromStdString(e.err));
        return false;
    }
    if (image.empty()) {
        m_error = QFileInfo::exists(path)
            ? QStringLiteral("image '%1': not a decodable image").arg(path)
            : QStringLiteral("image '%1': no such file").arg(path);
        return false;
    }
    frame.image = image;
    frame.index = m_next;
    frame.timestampS = 0;
    frame.name = QFileInfo(path).fileName();
    ++m_next;
    return true;
}

} // namespace tandem
