#pragma once

#include <vector>

#include <QFile>
#include <QString>

#include "annotation/imglabdataset.h"

namespace tandem {

/**
 * @brief The edit journal of a dataset: `<dataset>.journal` next to it, one JSON object a line,
 *        each written and flushed to the disk before the edit it records is applied.
 *
 * Every line holds the whole new state of what it changed, so replaying a line twice gives
 * what replaying it once gives:
 *
 *     {"dataset":"frames.xml","tandemDatasetJournal":1}                 (first line)
 *     {"image":{"boxes":[{"height":22,"label":"wifi_side","left":1,"top":2,"width":50}],
 *      "file":"f/3.png","height":480,"width":640},"index":3,"op":"image"}
 *     {"at":10,"images":[{...},{...}],"op":"images"}        (images from index `at` on)
 *     {"op":"name","value":"..."}    {"op":"comment","value":"..."}
 *
 * (QJsonDocument writes the keys of an object sorted.)
 *
 * A box holds every ImglabBox field (the optional ones only when set, as in the XML) and its
 * unknown attributes and elements (`extras`: `[{"name":..,"value":..}, {"name":..,"xml":..}]`).
 * A crash while a line is written leaves it cut short: replay() stops there, keeps what
 * came before, and the next append starts on a clean line.
 */
class DatasetJournal
{
public:
    /** @brief The journal of the dataset at @p datasetPath (nothing is opened yet). */
    explicit DatasetJournal(const QString& datasetPath);
    ~DatasetJournal();

    DatasetJournal(const DatasetJournal&) = delete;
    DatasetJournal& operator=(const DatasetJournal&) = delete;

    /** @brief `<datasetPath>.journal`. */
    static QString journalPath(const QString& datasetPath);
    const QString& path() const { return m_path; }
    bool exists() const;

    /** @brief Records the whole new state of image @p index. */
    bool appendImage(int index, const ImglabImage& image, QString* error);
    /** @brief Records images @p images placed from index @p at on. */
    bool appendImages(int at, const std::vector<ImglabImage>& images, QString* error);
    bool appendName(const QString& name, QString* error);
    bool appendComment(const QString& comment, QString* error);

    /**
     * @brief Applies the journal's edits to @p dataset, in order.
     * @param warning set when a line is damaged: "<journal>:<line>: <problem>"; the edits
     *        before it are applied, none after it, and the journal is cut back to them so
     *        that the next append starts on a clean line
     * @return the number of edits applied, -1 when the journal cannot be read at all
     */
    int replay(ImglabDataset* dataset, QString* warning);

    /** @brief Closes and deletes the journal file (after a save). */
    bool remove(QString* error);
    /** @brief Moves the journal aside to `<journal>.old` (the user chose not to recover it). */
    bool setAside(QString* error);
    void close();

    /** @brief One image as a journal line holds it, and back (for tests and tools). */
    static QByteArray imageJson(const ImglabImage& image);
    static bool imageFromJson(const QByteArray& json, ImglabImage* image, QString* problem);

private:
    bool append(const QByteArray& line, QString* error);

    QString m_datasetPath;
    QString m_path;
    QFile m_file;
};

} // namespace tandem
