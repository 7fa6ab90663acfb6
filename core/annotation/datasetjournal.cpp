#include "annotation/datasetjournal.h"

#include <unistd.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace tandem {

namespace {

const char* const kHeaderKey = "tandemDatasetJournal";

QJsonArray extrasJson(const std::vector<XmlExtra>& extras)
{
    QJsonArray a;
    for (const XmlExtra& e : extras) {
        if (e.isElement()) {
            a.append(QJsonObject{{QStringLiteral("name"), e.name}, {QStringLiteral("xml"), e.xml}});
        } else {
            a.append(
                QJsonObject{{QStringLiteral("name"), e.name}, {QStringLiteral("value"), e.value}});
        }
    }
    return a;
}

std::vector<XmlExtra> extrasFromJson(const QJsonValue& v)
{
    std::vector<XmlExtra> extras;
    for (const QJsonValue& e : v.toArray()) {
        const QJsonObject o = e.toObject();
        extras.push_back({o.value(QLatin1String("name")).toString(),
            o.value(QLatin1String("value")).toString(), o.value(QLatin1String("xml")).toString()});
    }
    return extras;
}

QJsonObject boxJson(const ImglabBox& b)
{
    QJsonObject o{{QStringLiteral("left"), b.rect.x}, {QStringLiteral("top"), b.rect.y},
        {QStringLiteral("width"), b.rect.width}, {QStringLiteral("height"), b.rect.height}};
    if (!b.label.isEmpty()) {
        o.insert(QStringLiteral("label"), b.label);
    }
    const auto flag = [&](const char* name, bool value) {
        if (value) {
            o.insert(QLatin1String(name), true);
        }
    };
    flag("ignore", b.ignore);
    flag("difficult", b.difficult);
    flag("truncated", b.truncated);
    flag("occluded", b.occluded);
    const auto number = [&](const char* name, double value) {
        if (value != 0) {
            o.insert(QLatin1String(name), value);
        }
    };
    number("pose", b.pose);
    number("detection_score", b.detectionScore);
    number("angle", b.angle);
    number("age", b.age);
    if (b.gender != ImglabBox::Gender::Unknown) {
        o.insert(QStringLiteral("gender"),
            b.gender == ImglabBox::Gender::Male ? QStringLiteral("male")
                                                : QStringLiteral("female"));
    }
    if (!b.parts.empty()) {
        QJsonArray parts;
        for (const ImglabBox::Part& p : b.parts) {
            QJsonObject part{{QStringLiteral("name"), p.name}, {QStringLiteral("x"), p.position.x},
                {QStringLiteral("y"), p.position.y}};
            if (!p.extras.empty()) {
                part.insert(QStringLiteral("extras"), extrasJson(p.extras));
            }
            parts.append(part);
        }
        o.insert(QStringLiteral("parts"), parts);
    }
    if (!b.extras.empty()) {
        o.insert(QStringLiteral("extras"), extrasJson(b.extras));
    }
    return o;
}

bool isInt(const QJsonValue& v)
{
    return v.isDouble() && v.toDouble() == double(v.toInt());
}

bool boxFromJson(const QJsonObject& o, ImglabBox* b, QString* problem)
{
    for (const char* key : {"left", "top", "width", "height"}) {
        if (!isInt(o.value(QLatin1String(key)))) {
            *problem = QStringLiteral("a box without a whole-number '%1'").arg(QLatin1String(key));
            return false;
        }
    }
    b->rect
        = cv::Rect(o.value(QLatin1String("left")).toInt(), o.value(QLatin1String("top")).toInt(),
            o.value(QLatin1String("width")).toInt(), o.value(QLatin1String("height")).toInt());
    b->label = o.value(QLatin1String("label")).toString();
    b->ignore = o.value(QLatin1String("ignore")).toBool();
    b->difficult = o.value(QLatin1String("difficult")).toBool();
    b->truncated = o.value(QLatin1String("truncated")).toBool();
    b->occluded = o.value(QLatin1String("occluded")).toBool();
    b->pose = o.value(QLatin1String("pose")).toDouble();
    b->detectionScore = o.value(QLatin1String("detection_score")).toDouble();
    b->angle = o.value(QLatin1String("angle")).toDouble();
    b->age = o.value(QLatin1String("age")).toDouble();
    const QString gender = o.value(QLatin1String("gender")).toString();
    b->gender = gender == QLatin1String("male") ? ImglabBox::Gender::Male
        : gender == QLatin1String("female")     ? ImglabBox::Gender::Female
                                                : ImglabBox::Gender::Unknown;
    for (const QJsonValue& v : o.value(QLatin1String("parts")).toArray()) {
        const QJsonObject p = v.toObject();
        if (!isInt(p.value(QLatin1String("x"))) || !isInt(p.value(QLatin1String("y")))) {
            *problem = QStringLiteral("a part without whole-number 'x' and 'y'");
            return false;
        }
        b->parts.push_back({p.value(QLatin1String("name")).toString(),
            {p.value(QLatin1String("x")).toInt(), p.value(QLatin1String("y")).toInt()},
            extrasFromJson(p.value(QLatin1String("extras")))});
    }
    b->extras = extrasFromJson(o.value(QLatin1String("extras")));
    return true;
}

QJsonObject imageObject(const ImglabImage& image)
{
    QJsonArray boxes;
    for (const ImglabBox& b : image.boxes) {
        boxes.append(boxJson(b));
    }
    QJsonObject o{{QStringLiteral("file"), image.file}, {QStringLiteral("boxes"), boxes}};
    if (image.width != 0 || image.height != 0) {
        o.insert(QStringLiteral("width"), image.width);
        o.insert(QStringLiteral("height"), image.height);
    }
    if (!image.extras.empty()) {
        o.insert(QStringLiteral("extras"), extrasJson(image.extras));
    }
    return o;
}

bool imageFromObject(const QJsonObject& o, ImglabImage* image, QString* problem)
{
    if (!o.value(QLatin1String("file")).isString()) {
        *problem = QStringLiteral("an image without a 'file'");
        return false;
    }
    image->file = o.value(QLatin1String("file")).toString();
    image->width = o.value(QLatin1String("width")).toInt();
    image->height = o.value(QLatin1String("height")).toInt();
    image->extras = extrasFromJson(o.value(QLatin1String("extras")));
    image->boxes.clear();
    for (const QJsonValue& v : o.value(QLatin1String("boxes")).toArray()) {
        ImglabBox b;
        if (!boxFromJson(v.toObject(), &b, problem)) {
            return false;
        }
        image->boxes.push_back(std::move(b));
    }
    return true;
}

QByteArray line(const QJsonObject& o)
{
    return QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n';
}

/** Applies one edit line; false with @p problem when it is not an edit of @p dataset. */
bool apply(const QJsonObject& o, ImglabDataset* dataset, QString* problem)
{
    const QString op = o.value(QLatin1String("op")).toString();
    if (op == QLatin1String("image")) {
        const QJsonValue index = o.value(QLatin1String("index"));
        if (!isInt(index) || index.toInt() < 0 || index.toInt() >= int(dataset->images.size())) {
            *problem = QStringLiteral("an edit of image %1, which the dataset (%2 images) lacks")
                           .arg(index.toDouble())
                           .arg(dataset->images.size());
            return false;
        }
        ImglabImage image;
        if (!imageFromObject(o.value(QLatin1String("image")).toObject(), &image, problem)) {
            return false;
        }
        dataset->images[size_t(index.toInt())] = std::move(image);
        return true;
    }
    if (op == QLatin1String("images")) {
        const QJsonValue at = o.value(QLatin1String("at"));
        if (!isInt(at) || at.toInt() < 0 || at.toInt() > int(dataset->images.size())) {
            *problem = QStringLiteral("images placed at %1, after the dataset's %2 images")
                           .arg(at.toDouble())
                           .arg(dataset->images.size());
            return false;
        }
        std::vector<ImglabImage> images;
        for (const QJsonValue& v : o.value(QLatin1String("images")).toArray()) {
            ImglabImage image;
            if (!imageFromObject(v.toObject(), &image, problem)) {
                return false;
            }
            images.push_back(std::move(image));
        }
        const size_t from = size_t(at.toInt());
        dataset->images.resize(std::max(dataset->images.size(), from + images.size()));
        std::move(images.begin(), images.end(), dataset->images.begin() + std::ptrdiff_t(from));
        return true;
    }
    if (op == QLatin1String("name") || op == QLatin1String("comment")) {
        if (!o.value(QLatin1String("value")).isString()) {
            *problem = QStringLiteral("a %1 edit without a value").arg(op);
            return false;
        }
        (op == QLatin1String("name") ? dataset->name : dataset->comment)
            = o.value(QLatin1String("value")).toString();
        return true;
    }
    *problem = QStringLiteral("an unknown edit '%1'").arg(op);
    return false;
}

} // namespace

DatasetJournal::DatasetJournal(const QString& datasetPath)
    : m_datasetPath(datasetPath)
    , m_path(journalPath(datasetPath))
    , m_file(m_path)
{ }

DatasetJournal::~DatasetJournal() = default;

QString DatasetJournal::journalPath(const QString& datasetPath)
{
    return datasetPath + QStringLiteral(".journal");
}

bool DatasetJournal::exists() const
{
    return QFileInfo::exists(m_path);
}

bool DatasetJournal::append(const QByteArray& text, QString* error)
{
    if (!m_file.isOpen()) {
        if (!m_file.open(QIODevice::WriteOnly | QIODevice::Append)) {
            *error = QStringLiteral("%1: cannot be written: %2").arg(m_path, m_file.errorString());
            return false;
        }
        if (m_file.size() == 0) {
            const QJsonObject header{{QLatin1String(kHeaderKey), 1},
                {QStringLiteral("dataset"), QFileInfo(m_datasetPath).fileName()}};
            if (m_file.write(line(header)) < 0) {
                *error = QStringLiteral("%1: write failed: %2").arg(m_path, m_file.errorString());
                return false;
            }
        }
    }
    // On the disk before the edit shows: a crash after this returns loses nothing.
    const qint64 before = m_file.size();
    if (m_file.write(text) != text.size() || !m_file.flush() || ::fsync(m_file.handle()) != 0) {
        *error = QStringLiteral("%1: write failed: %2").arg(m_path, m_file.errorString());
        // The refused edit must not stay in the journal, whole or in part: a later line would
        // stick to its fragment, or recovery would replay an edit that was never applied.
        m_file.close();
        QFile::resize(m_path, before);
        return false;
    }
    return true;
}

bool DatasetJournal::appendImage(int index, const ImglabImage& image, QString* error)
{
    return append(
        line({{QStringLiteral("op"), QStringLiteral("image")}, {QStringLiteral("index"), index},
            {QStringLiteral("image"), imageObject(image)}}),
        error);
}

bool DatasetJournal::appendImages(int at, const std::vector<ImglabImage>& images, QString* error)
{
    QJsonArray a;
    for (const ImglabImage& image : images) {
        a.append(imageObject(image));
    }
    return append(line({{QStringLiteral("op"), QStringLiteral("images")},
                      {QStringLiteral("at"), at}, {QStringLiteral("images"), a}}),
        error);
}

bool DatasetJournal::appendName(const QString& name, QString* error)
{
    return append(
        line({{QStringLiteral("op"), QStringLiteral("name")}, {QStringLiteral("value"), name}}),
        error);
}

bool DatasetJournal::appendComment(const QString& comment, QString* error)
{
    return append(line({{QStringLiteral("op"), QStringLiteral("comment")},
                      {QStringLiteral("value"), comment}}),
        error);
}

int DatasetJournal::replay(ImglabDataset* dataset, QString* warning)
{
    warning->clear();
    close();
    QFile file(m_path);
    if (!file.open(QIODevice::ReadOnly)) {
        *warning = QStringLiteral("%1: cannot be read: %2").arg(m_path, file.errorString());
        return -1;
    }
    const QByteArray bytes = file.readAll();
    file.close();
    int applied = 0;
    qint64 goodLength = 0; // the journal up to the end of the last good line
    qint64 at = 0;
    for (int lineNumber = 1; at < bytes.size(); ++lineNumber) {
        const qint64 end = bytes.indexOf('\n', at);
        const bool cutShort = end < 0;
        const QByteArray text = bytes.mid(at, cutShort ? -1 : end - at);
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(text, &parseError);
        QString problem;
        bool ok = !cutShort && doc.isObject();
        if (cutShort) {
            problem = QStringLiteral("cut short (a crash while it was written)");
        } else if (!ok) {
            problem = parseError.error != QJsonParseError::NoError
                ? QStringLiteral("damaged: %1").arg(parseError.errorString())
                : QStringLiteral("damaged: not a JSON object");
        } else if (lineNumber == 1) {
            ok = doc.object().value(QLatin1String(kHeaderKey)).toInt() == 1;
            if (!ok) {
                problem = QStringLiteral("not a Tandem dataset journal (version 1)");
            }
        } else {
            ok = apply(doc.object(), dataset, &problem);
            applied += ok ? 1 : 0;
        }
        if (!ok) {
            *warning = QStringLiteral("%1:%2: %3; the %4 edits before it are recovered")
                           .arg(m_path)
                           .arg(lineNumber)
                           .arg(problem)
                           .arg(applied);
            if (lineNumber == 1 && !cutShort) {
                return -1; // not ours: leave it as it is
            }
            if (!cutShort) {
                // The lines after a damaged one are not replayed but kept for a human to read.
                const QString copy = m_path + QStringLiteral(".damaged");
                QFile::remove(copy);
                QFile::copy(m_path, copy);
                *warning += QStringLiteral(" (the whole journal is kept in %1)").arg(copy);
            }
            QFile::resize(m_path, goodLength);
            return applied;
        }
        at = end + 1;
        goodLength = at;
    }
    return applied;
}

bool DatasetJournal::remove(QString* error)
{
    close();
    if (exists() && !QFile::remove(m_path)) {
        *error = QStringLiteral("%1: cannot be removed").arg(m_path);
        return false;
    }
    return true;
}

bool DatasetJournal::setAside(QString* error)
{
    close();
    if (!exists()) {
        return true;
    }
    const QString old = m_path + QStringLiteral(".old");
    QFile::remove(old);
    if (!QFile::rename(m_path, old)) {
        *error = QStringLiteral("%1: cannot be moved to %2").arg(m_path, old);
        return false;
    }
    return true;
}

void DatasetJournal::close()
{
    if (m_file.isOpen()) {
        m_file.close();
    }
}

QByteArray DatasetJournal::imageJson(const ImglabImage& image)
{
    return QJsonDocument(imageObject(image)).toJson(QJsonDocument::Compact);
}

bool DatasetJournal::imageFromJson(const QByteArray& json, ImglabImage* image, QString* problem)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (!doc.isObject()) {
        *problem = parseError.errorString();
        return false;
    }
    return imageFromObject(doc.object(), image, problem);
}

} // namespace tandem
