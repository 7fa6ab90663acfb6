#include "appsettings.h"

#include <QDir>
#include <QLocale>
#include <QSettings>
#include <QStandardPaths>

namespace tandem::appsettings {

namespace {

QString key(const char* k)
{
    return QString::fromLatin1(k);
}

/** The saved number under @p k when it is one within [lo, hi], else @p fallback. */
double number(const QSettings& s, const char* k, double lo, double hi, double fallback)
{
    bool ok = false;
    const double v = s.value(key(k)).toDouble(&ok);
    return ok && v >= lo && v <= hi ? v : fallback;
}

} // namespace

QStringList languages()
{
    return {QStringLiteral("en"), QStringLiteral("hr"), QStringLiteral("fr")};
}

QString languageName(const QString& code)
{
    if (code == QLatin1String("hr")) {
        return QStringLiteral("Hrvatski");
    }
    if (code == QLatin1String("fr")) {
        return QStringLiteral("Français");
    }
    return QStringLiteral("English");
}

QString chooseLanguage(const QSettings& settings, const QString& commandLine)
{
    if (!commandLine.isEmpty()) {
        return commandLine;
    }
    const QString saved = settings.value(key(kLanguage)).toString();
    if (languages().contains(saved)) {
        return saved;
    }
    return QLocale::system().name().section(QLatin1Char('_'), 0, 0);
}

DecisionOptions loadDecision(const QSettings& s, DecisionOptions o)
{
    o.minNeighbours = int(number(s, kMinNeighbours, 0, 200, o.minNeighbours));
    o.minPercentage = number(s, kMinPercentage, 0, 100, o.minPercentage);
    o.historyLength = int(number(s, kHistoryLength, 1, 100, o.historyLength));
    o.historyCount = historyCountNamed(s.value(key(kHistoryCount)).toString().toStdString())
                         .value_or(o.historyCount);
    return o;
}

void saveDecision(QSettings& s, const DecisionOptions& o)
{
    s.setValue(key(kMinNeighbours), o.minNeighbours);
    s.setValue(key(kMinPercentage), o.minPercentage);
    s.setValue(key(kHistoryLength), o.historyLength);
    s.setValue(key(kHistoryCount), QLatin1String(historyCountName(o.historyCount)));
}

SearchOptions loadSearch(const QSettings& s, SearchOptions o)
{
    o.scaleFactor = number(s, kScaleFactor, 1.01, 1.5, o.scaleFactor);
    o.minSize.width = int(number(s, kMinWidth, 0, 640, o.minSize.width));
    o.trackingMargin = number(s, kTrackingMargin, 0, 3, o.trackingMargin);
    o.autoGain = s.value(key(kAutoGain), o.autoGain).toBool();
    o.equalizeHistogram = s.value(key(kEqualize), o.equalizeHistogram).toBool();
    return o;
}

void saveSearch(QSettings& s, const SearchOptions& o)
{
    s.setValue(key(kScaleFactor), o.scaleFactor);
    s.setValue(key(kMinWidth), o.minSize.width);
    s.setValue(key(kTrackingMargin), o.trackingMargin);
    s.setValue(key(kAutoGain), o.autoGain);
    s.setValue(key(kEqualize), o.equalizeHistogram);
}

FollowOptions loadFollow(const QSettings& s, FollowOptions o)
{
    o.setPointCm = number(s, kSetPoint, 40, 400, o.setPointCm);
    o.distanceGain = number(s, kDistanceGain, 0, 10, o.distanceGain);
    o.bearingGain = number(s, kBearingGain, 0, 20, o.bearingGain);
    MeasurementPath path;
    if (measurementPathFromName(s.value(key(kFilter)).toString(), &path)) {
        o.path = path;
    }
    o.useHeading = s.value(key(kHeading), o.useHeading).toBool();
    return o;
}

void saveFollow(QSettings& s, const FollowOptions& o)
{
    s.setValue(key(kSetPoint), o.setPointCm);
    s.setValue(key(kDistanceGain), o.distanceGain);
    s.setValue(key(kBearingGain), o.bearingGain);
    s.setValue(key(kFilter), measurementPathName(o.path));
    s.setValue(key(kHeading), o.useHeading);
}

QString recordingsDir(const QSettings& s)
{
    const QString saved = s.value(key(kRecordingsDir)).toString();
    if (!saved.isEmpty()) {
        return saved;
    }
    QString videos = QStandardPaths::writableLocation(QStandardPaths::MoviesLocation);
    if (videos.isEmpty()) {
        videos = QDir::homePath();
    }
    return QDir(videos).filePath(QStringLiteral("Tandem"));
}

} // namespace tandem::appsettings
