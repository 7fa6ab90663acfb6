#pragma once

#include "video/framesource.h"

namespace tandem {

/**
 * @brief Still images read one after the other: one file, or a folder's images sorted by name.
 */
class ImageFolderSource final : public FrameSource
{
public:
    /** @brief Reads the given files in the given order. */
    explicit ImageFolderSource(QStringList files, QString description = {});

    /**
     * @brief The images of @p dir (by imageFileSuffixes()), sorted by name.
     * @return null with @p error set when the folder cannot be read or holds no image
     */
    static std::unique_ptr<ImageFolderSource> fromDirectory(const QString& dir, QString* error);

    bool read(Frame& frame) override;
    QString errorString() const override { return m_error; }
    QString description() const override { return m_description; }

    const QStringList& files() const { return m_files; }

private:
    QStringList m_files;
    QString m_description;
    QString m_error;
    int m_next = 0;
};

} // namespace tandem
