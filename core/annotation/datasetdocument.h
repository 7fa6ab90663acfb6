#pragma once

#include <memory>
#include <vector>

#include <QDateTime>
#include <QObject>
#include <QString>

#include "annotation/imglabdataset.h"

namespace tandem {

class DatasetJournal;

/**
 * @brief An imglab dataset open for editing: the file, the data, and the journal that keeps
 *        every edit safe before it shows.
 *
 * Every change goes through setBoxes() (or the other setters): the change is appended to the
 * journal `<dataset>.journal` next to the file and flushed, then applied, then announced. A
 * save writes the file atomically and removes the journal. Opening a dataset whose journal is
 * newer than the file can replay the journal (recover()), so a crash loses nothing the user saw.
 *
 * Undo and redo live in the GUI (a `QUndoStack` whose commands call setBoxes() with the old and
 * the new boxes); the document knows only the current state.
 */
class DatasetDocument : public QObject
{
    Q_OBJECT

public:
    explicit DatasetDocument(QObject* parent = nullptr);
    ~DatasetDocument() override;

    /**
     * @brief Opens @p path. It must exist, unless its journal does (a new dataset that crashed
     *        before its first save): the document is then empty, for recover().
     *
     * A journal found here is left alone: call hasRecoverableJournal() and then recover() or
     * discardJournal(). An edit made before either sets the old journal aside
     * (`<dataset>.journal.old`) rather than mixing it with the new edits.
     * @param error "<file>:<line>:<column>: <problem>" on failure; the document is unchanged
     */
    bool open(const QString& path, QString* error);

    /**
     * @brief A new dataset at @p path (not yet written) holding @p dataset; its name, comment
     *        and images are journalled at once, so a crash before the first save keeps them.
     *        A journal left at @p path is set aside first (`.journal.old`).
     * @return false when the journal cannot be written (the document is then empty)
     */
    bool create(const QString& path, ImglabDataset dataset, QString* error = nullptr);

    /** @brief Whether @p path has a journal newer than itself, i.e. edits that were not saved. */
    static bool hasRecoverableJournal(const QString& path);

    /**
     * @brief Replays the journal of the open dataset onto it (after open()); the document is
     *        then modified and the journal kept until the next save.
     * @param error names the journal's file and line when it is damaged; the edits before the
     *        damaged line are recovered (a crash can cut the last line short)
     * @return the number of edits recovered, -1 on an error that recovered nothing (the
     *         journal is then not Tandem's, or unreadable)
     */
    int recover(QString* error);

    /** @brief Drops the journal without replaying it (the user chose not to recover); it is
     *         kept as `<dataset>.journal.old` until the next one is set aside. */
    void discardJournal();

    /** @brief Writes the dataset (atomically) and removes the journal. */
    bool save(QString* error);
    /** @brief Writes to @p path, which becomes the document's file. */
    bool saveAs(const QString& path, QString* error);

    const QString& path() const { return m_path; }
    const ImglabDataset& dataset() const { return m_dataset; }
    int imageCount() const { return int(m_dataset.images.size()); }
    const ImglabImage& image(int index) const { return m_dataset.images[size_t(index)]; }
    /** @brief The image's file resolved against the dataset's folder. */
    QString imagePath(int index) const;
    bool isModified() const { return m_modified; }

    /**
     * @brief Replaces the boxes of image @p index: journalled, applied, then boxesChanged().
     * @return false (with @p error) when the journal cannot be written; nothing changes then
     */
    bool setBoxes(int index, std::vector<ImglabBox> boxes, QString* error = nullptr);
    /** @brief Replaces image @p index whole (file, size, boxes); journalled like setBoxes(). */
    bool setImage(int index, ImglabImage image, QString* error = nullptr);
    /** @brief Appends images (New Dataset from Images/Video); journalled like setBoxes(). */
    bool appendImages(std::vector<ImglabImage> images, QString* error = nullptr);
    bool setName(const QString& name, QString* error = nullptr);
    bool setComment(const QString& comment, QString* error = nullptr);

Q_SIGNALS:
    void boxesChanged(int index);
    void imagesChanged();
    void modifiedChanged(bool modified);

private:
    /** Journals with @p write, then applies with @p apply; the old journal first goes aside. */
    template <typename Write, typename Apply> bool edit(Write write, Apply apply, QString* error);
    void setModified(bool modified);

    QString m_path;
    ImglabDataset m_dataset;
    std::unique_ptr<DatasetJournal> m_journal;
    bool m_modified = false;
    bool m_journalUndecided = false; ///< a journal found by open(), neither recovered nor dropped
};

} // namespace tandem
