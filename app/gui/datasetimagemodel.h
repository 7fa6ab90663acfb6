#pragma once

#include <QAbstractListModel>

namespace tandem {

class DatasetDocument;

/**
 * @brief The images of an open dataset for a list view: the file's name and its box count.
 *
 * Everything it shows is in the document already: no image file is read, so a dataset of ten
 * thousand images opens and scrolls at once (with a view of uniform item sizes).
 */
class DatasetImageModel : public QAbstractListModel
{
    Q_OBJECT

public:
    enum Role
    {
        BoxCountRole = Qt::UserRole + 1, ///< int
        FileRole,                        ///< the image's file as the dataset writes it
    };

    explicit DatasetImageModel(QObject* parent = nullptr);

    /** @brief Shows @p document (none: empty); follows its boxesChanged() and imagesChanged(). */
    void setDocument(DatasetDocument* document);
    DatasetDocument* document() const { return m_document; }

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

private:
    DatasetDocument* m_document = nullptr;
};

} // namespace tandem
