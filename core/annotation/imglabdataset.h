#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include <QString>

namespace tandem {

/**
 * @brief One box of an imglab dataset: a rectangle, an optional label and ignore flag, parts.
 */
struct ImglabBox
{
    cv::Rect rect;
    QString label;
    bool ignore = false;
    struct Part
    {
        QString name;
        cv::Point position;
    };
    std::vector<Part> parts;
};

struct ImglabImage
{
    QString file; ///< as written in the file: relative to the dataset's folder or absolute
    std::vector<ImglabBox> boxes;
};

/**
 * @brief dlib imglab's XML annotation format (BRIEF §4): `<dataset><name/><comment/><images>
 *        <image file='...'><box top='' left='' width='' height=''>...</box></image></images>`.
 */
struct ImglabDataset
{
    QString name;
    QString comment;
    std::vector<ImglabImage> images;

    /**
     * @brief Reads a dataset file.
     * @param error set to "<file>:<line>: <problem>" on failure
     */
    static std::optional<ImglabDataset> load(const QString& path, QString* error);

    /**
     * @brief Writes the dataset to @p path through a temporary file renamed into place, so that
     *        a failure never leaves a half-written file.
     */
    bool save(const QString& path, QString* error) const;

    /** @brief @p file of an image resolved against the folder of the dataset at @p datasetPath. */
    static QString resolve(const QString& datasetPath, const QString& file);
};

} // namespace tandem
