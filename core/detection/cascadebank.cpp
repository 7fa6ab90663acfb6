#include "detection/cascadebank.h"

#include "detection/stumpcascade.h"

#include <opencv2/objdetect.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace tandem {

struct CascadeBank::Entry
{
    CascadeInfo info;
    cv::CascadeClassifier classifier;
    StumpCascade own;
};

CascadeBank::CascadeBank() = default;
CascadeBank::~CascadeBank() = default;
CascadeBank::CascadeBank(CascadeBank&&) noexcept = default;
CascadeBank& CascadeBank::operator=(CascadeBank&&) noexcept = default;

namespace {

/** CascadeClassifier::getFeatureType()'s values (OpenCV's internal FeatureEvaluator enum). */
QString featureTypeName(int type)
{
    switch (type) {
    case 0:
        return QStringLiteral("HAAR");
    case 1:
        return QStringLiteral("LBP");
    case 2:
        return QStringLiteral("HOG");
    default:
        return QStringLiteral("unknown");
    }
}

/** OpenCV's messages carry its own source file and function; keep what a user can act on. */
QString describeOpenCvError(const cv::Exception& e)
{
    if (e.code == cv::Error::StsParseError) {
        // The XML parser reports "<file>(<line>): <problem>" in the function field.
        const QString where = QString::fromStdString(e.func);
        const qsizetype open = where.lastIndexOf(QLatin1String("("));
        const qsizetype close = where.indexOf(QLatin1String("): "), open);
        if (open >= 0 && close > open) {
            return QStringLiteral("line %1: %2")
                .arg(where.mid(open + 1, close - open - 1), where.mid(close + 3));
        }
        return where;
    }
    return QString::fromStdString(e.err).trimmed();
}

} // namespace

bool CascadeBank::load(const QString& path)
{
    const QFileInfo file(path);
    auto fail = [&](const QString& problem) {
        m_errors.push_back({path, QStringLiteral("cascade '%1': %2").arg(path, problem)});
        return false;
    };
    if (!file.exists()) {
        return fail(QStringLiteral("no such file"));
    }
    if (file.isDir()) {
        return fail(QStringLiteral("is a folder, not a cascade XML file"));
    }
    if (!file.isReadable()) {
        return fail(QStringLiteral("not readable (permissions)"));
    }
    if (file.size() == 0) {
        return fail(QStringLiteral("empty file"));
    }

    auto entry = std::make_unique<Entry>();
    try {
        if (!entry->classifier.load(QFile::encodeName(file.absoluteFilePath()).toStdString())) {
            return fail(QStringLiteral("not an OpenCV cascade (no stages, features or window "
                                       "size that OpenCV can read)"));
        }
    } catch (const cv::Exception& e) {
        // Parse errors and unreadable files are bad XML; anything else is XML without a cascade.
        if (e.code == cv::Error::StsParseError || e.code == cv::Error::StsBadArg) {
            return fail(QStringLiteral("malformed cascade XML: %1").arg(describeOpenCvError(e)));
        }
        return fail(QStringLiteral("not an OpenCV cascade (%1)").arg(describeOpenCvError(e)));
    } catch (const std::exception& e) {
        return fail(QStringLiteral("cannot be read: %1").arg(QString::fromUtf8(e.what())));
    }
    if (entry->classifier.empty()) {
        return fail(QStringLiteral("OpenCV loaded no classifier from it"));
    }

    entry->info.name = file.completeBaseName();
    entry->info.path = file.absoluteFilePath();
    entry->info.windowSize = entry->classifier.getOriginalWindowSize();
    entry->info.featureType = featureTypeName(entry->classifier.getFeatureType());
    entry->info.role = cascadeRoleFromName(entry->info.name);
    entry->info.ownEvaluator
        = entry->own.load(entry->info.path) && entry->own.windowSize() == entry->info.windowSize;
    m_cascades.push_back(std::move(entry));
    return true;
}

int CascadeBank::load(const QStringList& paths)
{
    int loaded = 0;
    for (const QString& path : paths) {
        loaded += load(path) ? 1 : 0;
    }
    return loaded;
}

int CascadeBank::loadDirectory(const QString& dirPath)
{
    const QDir dir(dirPath);
    if (!dir.exists()) {
        m_errors.push_back(
            {dirPath, QStringLiteral("cascades folder '%1': no such folder").arg(dirPath)});
        return 0;
    }
    const QStringList files
        = dir.entryList({QStringLiteral("*.xml")}, QDir::Files | QDir::Readable, QDir::Name);
    if (files.isEmpty()) {
        m_errors.push_back(
            {dirPath, QStringLiteral("cascades folder '%1': holds no *.xml file").arg(dirPath)});
        return 0;
    }
    QStringList paths;
    for (const QString& f : files) {
        paths << dir.filePath(f);
    }
    return load(paths);
}

void CascadeBank::clear()
{
    m_cascades.clear();
    m_errors.clear();
}

const CascadeInfo& CascadeBank::info(int index) const
{
    return m_cascades.at(size_t(index))->info;
}

cv::CascadeClassifier& CascadeBank::classifier(int index)
{
    return m_cascades.at(size_t(index))->classifier;
}

const StumpCascade* CascadeBank::ownEvaluator(int index) const
{
    const Entry& e = *m_cascades.at(size_t(index));
    return e.info.ownEvaluator ? &e.own : nullptr;
}

int CascadeBank::indexOf(const QString& name) const
{
    for (int i = 0; i < size(); ++i) {
        if (m_cascades[size_t(i)]->info.name == name) {
            return i;
        }
    }
    return -1;
}

QStringList CascadeBank::names() const
{
    QStringList out;
    for (const auto& e : m_cascades) {
        out << e->info.name;
    }
    return out;
}

QString CascadeBank::errorString() const
{
    QStringList lines;
    for (const auto& e : m_errors) {
        lines << e.message;
    }
    return lines.join(QLatin1Char('\n'));
}

} // namespace tandem
