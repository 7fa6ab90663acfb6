#include "annotation/datasetdocument.h"

#include <QFile>
#include <QFileInfo>

#include "annotation/datasetjournal.h"

namespace tandem {

namespace {

void setError(QString* error, const QString& message)
{
    if (error) {
        *error = message;
    }
}

} // namespace

DatasetDocument::DatasetDocument(QObject* parent)
    : QObject(parent)
{ }

DatasetDocument::~DatasetDocument() = default;

bool DatasetDocument::open(const QString& path, QString* error)
{
    ImglabDataset dataset;
    const bool journalOnly
        = !QFileInfo::exists(path) && QFileInfo::exists(DatasetJournal::journalPath(path));
    if (!journalOnly) {
        QString problem;
        auto loaded = ImglabDataset::load(path, &problem);
        if (!loaded) {
            setError(error, problem);
            return false;
        }
        dataset = std::move(*loaded);
    }
    m_path = path;
    m_dataset = std::move(dataset);
    m_journal = std::make_unique<DatasetJournal>(path);
    m_journalUndecided = m_journal->exists();
    Q_EMIT imagesChanged();
    setModified(false);
    return true;
}

bool DatasetDocument::create(const QString& path, ImglabDataset dataset, QString* error)
{
    m_path = path;
    m_dataset = ImglabDataset{};
    m_dataset.extras = dataset.extras;
    m_dataset.imagesExtras = dataset.imagesExtras;
    m_dataset.latin1Bytes = dataset.latin1Bytes;
    m_journal = std::make_unique<DatasetJournal>(path);
    m_journalUndecided = m_journal->exists();
    m_modified = false;
    Q_EMIT imagesChanged();
    bool ok = setName(dataset.name, error) && setComment(dataset.comment, error);
    if (ok && !dataset.images.empty()) {
        ok = appendImages(std::move(dataset.images), error);
    }
    setModified(true);
    return ok;
}

bool DatasetDocument::hasRecoverableJournal(const QString& path)
{
    const QFileInfo journal(DatasetJournal::journalPath(path));
    if (!journal.exists() || journal.size() == 0) {
        return false;
    }
    const QFileInfo file(path);
    return !file.exists() || journal.lastModified() >= file.lastModified();
}

int DatasetDocument::recover(QString* error)
{
    if (!m_journal) {
        setError(error, QStringLiteral("no dataset is open"));
        return -1;
    }
    QString warning;
    const int edits = m_journal->replay(&m_dataset, &warning);
    setError(error, warning);
    m_journalUndecided = edits < 0;
    if (edits > 0) {
        Q_EMIT imagesChanged();
        setModified(true);
    }
    return edits;
}

void DatasetDocument::discardJournal()
{
    if (m_journal) {
        QString ignored;
        m_journal->setAside(&ignored);
    }
    m_journalUndecided = false;
}

bool DatasetDocument::save(QString* error)
{
    return saveAs(m_path, error);
}

bool DatasetDocument::saveAs(const QString& path, QString* error)
{
    QString problem;
    if (!m_dataset.save(path, &problem)) {
        setError(error, problem);
        return false;
    }
    // The file holds every edit now: the journal has nothing left to recover.
    if (m_journal && !m_journal->remove(&problem)) {
        setError(error, problem);
    }
    if (path != m_path) {
        m_path = path;
        m_journal = std::make_unique<DatasetJournal>(path);
        m_journal->setAside(&problem);
    }
    m_journalUndecided = false;
    setModified(false);
    return true;
}

QString DatasetDocument::imagePath(int index) const
{
    return ImglabDataset::resolve(m_path, image(index).file);
}

template <typename Write, typename Apply>
bool DatasetDocument::edit(Write write, Apply apply, QString* error)
{
    if (!m_journal) {
        setError(error, QStringLiteral("no dataset is open"));
        return false;
    }
    QString problem;
    if (m_journalUndecided) {
        if (!m_journal->setAside(&problem)) {
            setError(error, problem);
            return false;
        }
        m_journalUndecided = false;
    }
    if (!write(&problem)) {
        setError(error, problem);
        return false;
    }
    apply();
    setModified(true);
    return true;
}

bool DatasetDocument::setBoxes(int index, std::vector<ImglabBox> boxes, QString* error)
{
    if (index < 0 || index >= imageCount()) {
        setError(
            error, QStringLiteral("no image %1 (the dataset has %2)").arg(index).arg(imageCount()));
        return false;
    }
    ImglabImage image = m_dataset.images[size_t(index)];
    image.boxes = std::move(boxes);
    return setImage(index, std::move(image), error);
}

bool DatasetDocument::setImage(int index, ImglabImage image, QString* error)
{
    if (index < 0 || index >= imageCount()) {
        setError(
            error, QStringLiteral("no image %1 (the dataset has %2)").arg(index).arg(imageCount()));
        return false;
    }
    return edit([&](QString* problem) { return m_journal->appendImage(index, image, problem); },
        [&] {
            m_dataset.images[size_t(index)] = std::move(image);
            Q_EMIT boxesChanged(index);
        },
        error);
}

bool DatasetDocument::appendImages(std::vector<ImglabImage> images, QString* error)
{
    const int at = imageCount();
    return edit([&](QString* problem) { return m_journal->appendImages(at, images, problem); },
        [&] {
            std::move(images.begin(), images.end(), std::back_inserter(m_dataset.images));
            Q_EMIT imagesChanged();
        },
        error);
}

bool DatasetDocument::setName(const QString& name, QString* error)
{
    return edit([&](QString* problem) { return m_journal->appendName(name, problem); },
        [&] { m_dataset.name = name; }, error);
}

bool DatasetDocument::setComment(const QString& comment, QString* error)
{
    return edit([&](QString* problem) { return m_journal->appendComment(comment, problem); },
        [&] { m_dataset.comment = comment; }, error);
}

void DatasetDocument::setModified(bool modified)
{
    if (modified != m_modified) {
        m_modified = modified;
        Q_EMIT modifiedChanged(modified);
    }
}

} // namespace tandem
