#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include <QString>
#include <QStringList>

namespace tandem {

/**
 * @brief An XML attribute or element that Tandem does not know, kept so that a load and a save
 *        give it back unchanged (a tool newer than dlib 19.24 may write more than it reads).
 */
struct XmlExtra
{
    /** An attribute (`name='value'`) when @p xml is empty, else a whole element as written. */
    QString name;
    QString value;
    QString xml; ///< the element's own text, from `<` to its closing `>`
};

/**
 * @brief One box of an imglab dataset, with every field dlib 19.24's
 *        `image_dataset_metadata::box` reads and writes.
 *
 * dlib writes an optional field only when it differs from its default (false, 0, unknown), so
 * the defaults here are dlib's.
 */
struct ImglabBox
{
    cv::Rect rect; ///< `left`, `top`, `width`, `height`
    QString label; ///< the `<label>` child, empty when none
    bool ignore = false;
    bool difficult = false;
    bool truncated = false;
    bool occluded = false;
    double pose = 0;
    double detectionScore = 0; ///< `detection_score`
    double angle = 0;          ///< radians, clockwise positive (dlib's convention)
    double age = 0;
    enum class Gender
    {
        Unknown,
        Male,
        Female
    };
    Gender gender = Gender::Unknown;
    struct Part
    {
        QString name;
        cv::Point position;
    };
    /** The `<part name x y>` children in file order (dlib keeps them in a map by name). */
    std::vector<Part> parts;
    /** Attributes and child elements dlib does not know, in file order. */
    std::vector<XmlExtra> extras;
};

struct ImglabImage
{
    QString file; ///< as written in the file: relative to the dataset's folder or absolute
    std::vector<ImglabBox> boxes;
    int width = 0;  ///< optional `width` attribute, 0 when absent (dlib's default)
    int height = 0; ///< optional `height` attribute, 0 when absent
    std::vector<XmlExtra> extras;
};

/**
 * @brief dlib imglab's XML annotation format (BRIEF §4): `<dataset><name/><comment/><images>
 *        <image file='...'><box top='' left='' width='' height=''>...</box></image></images>`.
 *
 * Read and written as dlib 19.24 reads and writes it (`image_dataset_metadata.cpp`): the
 * stylesheet processing instruction, single-quoted attributes, the optional fields only where
 * they differ from dlib's defaults. What dlib does not know survives a load and a save.
 */
struct ImglabDataset
{
    QString name;
    QString comment;
    std::vector<ImglabImage> images;
    std::vector<XmlExtra> extras; ///< unknown children of `<dataset>`

    /**
     * @brief Reads a dataset file.
     * @param error set to "<file>:<line>:<column>: <problem>" on failure
     */
    static std::optional<ImglabDataset> load(const QString& path, QString* error);

    /**
     * @brief Reads a dataset file, collecting every problem rather than stopping at the first
     *        one that still lets the reader go on (`tandem-cli dataset check`).
     * @param errors one "<file>:<line>:<column>: <problem>" per problem
     * @return the dataset when there was no problem
     */
    static std::optional<ImglabDataset> check(const QString& path, QStringList* errors);

    /**
     * @brief Writes the dataset to @p path through a temporary file renamed into place, so that
     *        a failure never leaves a half-written file.
     */
    bool save(const QString& path, QString* error) const;

    /** @brief @p file of an image resolved against the folder of the dataset at @p datasetPath. */
    static QString resolve(const QString& datasetPath, const QString& file);
};

} // namespace tandem
