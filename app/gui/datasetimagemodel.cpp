#include "datasetimagemodel.h"

#include <QBrush>
#include <QPalette>

#include "annotation/datasetdocument.h"

namespace tandem {

DatasetImageModel::DatasetImageModel(QObject* parent)
    : QAbstractListModel(parent)
{ }

void DatasetImageModel::setDocument(DatasetDocument* document)
{
    beginResetModel();
    if (m_document) {
        disconnect(m_document, nullptr, this, nullptr);
    }
    m_document = document;
    if (m_document) {
        connect(m_document, &DatasetDocument::boxesChanged, this, [this](int row) {
            const QModelIndex i = index(row);
            Q_EMIT dataChanged(i, i, {Qt::DisplayRole, BoxCountRole});
        });
        connect(m_document, &DatasetDocument::imagesChanged, this, [this] {
            beginResetModel();
            endResetModel();
        });
        connect(m_document, &QObject::destroyed, this, [this] {
            beginResetModel();
            m_document = nullptr;
            endResetModel();
        });
    }
    endResetModel();
}

int DatasetImageModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() || !m_document ? 0 : m_document->imageCount();
}

QVariant DatasetImageModel::data(const QModelIndex& index, int role) const
{
    if (!m_document || !index.isValid() || index.row() >= m_document->imageCount()) {
        return {};
    }
    const ImglabImage& image = m_document->image(index.row());
    const int boxes = int(image.boxes.size());
    switch (role) {
    case Qt::DisplayRole: {
        // The name after the last separator, without a QFileInfo (no file system access).
        const qsizetype slash = image.file.lastIndexOf(u'/');
        const QString name = slash < 0 ? image.file : image.file.mid(slash + 1);
        return QStringLiteral("%1  [%2]").arg(name).arg(boxes);
    }
    case Qt::ToolTipRole:
        return image.file;
    case Qt::ForegroundRole:
        if (boxes == 0) {
            return QPalette().brush(QPalette::Disabled, QPalette::Text);
        }
        return {};
    case BoxCountRole:
        return boxes;
    case FileRole:
        return image.file;
    default:
        return {};
    }
}

} // namespace tandem
