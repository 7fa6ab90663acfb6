#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include <QByteArray>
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
    QString name;  ///< the attribute's (qualified) name, or the element's
    QString value; ///< the attribute's value, unescaped
    QString xml;   ///< the element's own text as in the file, from `<` to its closing `>`

    bool isElement() const { return !xml.isEmpty(); }
    bool operator==(const XmlExtra&) const = default;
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
        std::vector<XmlExtra> extras{}; ///< unknown attributes and children of the `<part>`

        bool operator==(const Part&) const = default;
    };
    /**
     * The `<part name x y>` children in file order (dlib keeps them in a map by name, so a
     * name appears once; save() writes them sorted by name, as dlib does).
     */
    std::vector<Part> parts;
    /** Attributes and child elements dlib does not know, in file order. */
    std::vector<XmlExtra> extras{};

    bool operator==(const ImglabBox&) const = default;
};

struct ImglabImage
{
    QString file; ///< as written in the file: relative to the dataset's folder or absolute
    std::vector<ImglabBox> boxes{};
    int width = 0;  ///< optional `width` attribute, 0 when absent (dlib's default)
    int height = 0; ///< optional `height` attribute, 0 when absent
    /** Unknown attributes and children of the `<image>`, in file order. */
    std::vector<XmlExtra> extras{};

    bool operator==(const ImglabImage&) const = default;
};

/**
 * @brief dlib imglab's XML annotation format (BRIEF §4): `<dataset><name/><comment/><images>
 *        <image file='...'><box top='' left='' width='' height=''>...</box></image></images>`.
 *
 * Read and written as dlib 19.24 reads and writes it (`image_dataset_metadata.cpp`): the
 * stylesheet processing instruction, single-quoted attributes in dlib's order, the optional
 * fields only where they differ from dlib's defaults, doubles as dlib's `ostream` writes them
 * (`%.6g`, more digits only when six would change the value), `width`/`height` of an image only
 * when one is set (dlib: both). A file dlib wrote loads and saves back byte for byte. What dlib
 * does not know survives a load and a save.
 *
 * Text encoding: dlib declares ISO-8859-1 but writes the bytes of its `std::string`s as they
 * are (UTF-8 on Linux). A file whose bytes are valid UTF-8 is read as UTF-8 whatever it
 * declares; any other file is read as ISO-8859-1 (latin1Bytes), and save() writes each in the
 * encoding it was read with, so the bytes of every name survive.
 *
 * Where dlib and XML differ: dlib writes names without escaping and does not unescape
 * attributes. Tandem writes well-formed XML (`&amp;`, `&lt;`, `&gt;`, `&apos;` in attributes,
 * `&amp;`, `&lt;`, `&gt;` in text), so a file name holding one of `& < > '` reads differently in
 * dlib; dlib's own file with such a name is not XML and is refused with its line and column.
 */
struct ImglabDataset
{
    QString name;
    QString comment;
    std::vector<ImglabImage> images;
    std::vector<XmlExtra> extras;       ///< unknown attributes and children of `<dataset>`
    std::vector<XmlExtra> imagesExtras; ///< unknown attributes and children of `<images>`
    /** The file was not valid UTF-8 and was read, and is written, as ISO-8859-1. */
    bool latin1Bytes = false;

    bool operator==(const ImglabDataset&) const = default;

    /**
     * @brief Reads a dataset file.
     * @param error set to "<file>:<line>:<column>: <problem>" on failure
     */
    static std::optional<ImglabDataset> load(const QString& path, QString* error);

    /**
     * @brief Reads a dataset file, collecting every problem rather than stopping at the first
     *        one that still lets the reader go on (`tandem-cli dataset check`).
     * @param errors one "<file>:<line>:<column>: <problem>" per problem
     * @param imagePositions if given, "<line>:<column>" of each `<image>`, in dataset order
     * @return the dataset when there was no problem
     */
    static std::optional<ImglabDataset> check(
        const QString& path, QStringList* errors, QStringList* imagePositions = nullptr);

    /**
     * @brief Writes the dataset to @p path through a temporary file renamed into place, so that
     *        a failure never leaves a half-written file.
     */
    bool save(const QString& path, QString* error) const;

    /** @brief The dataset as save() writes it (the bytes of the file). */
    QByteArray toXml() const;
    /**
     * @brief Reads a dataset from @p bytes; @p path only names it in the errors.
     * @param errors every problem found, each "<path>:<line>:<column>: <problem>" (line and
     *        column from 1, the column in characters)
     * @param firstOnly stop at the first problem (load())
     * @param imagePositions if given, "<line>:<column>" of each `<image>`, in dataset order
     */
    static std::optional<ImglabDataset> fromXml(const QByteArray& bytes, const QString& path,
        QStringList* errors, bool firstOnly = false, QStringList* imagePositions = nullptr);

private:
    QByteArray write(bool latin1, bool* failed = nullptr) const;

public:
    /** @brief @p file of an image resolved against the folder of the dataset at @p datasetPath. */
    static QString resolve(const QString& datasetPath, const QString& file);
};

} // namespace tandem
