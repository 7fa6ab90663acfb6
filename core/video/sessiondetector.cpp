#include "video/sessiondetector.h"

#include <QDir>
#include <QFileInfo>

#include "detection/cascadebank.h"
#include "detection/detector.h"

namespace tandem {

std::unique_ptr<Detector> sessionDetector(const SessionSettings& settings,
    const QString& cascadesDir, QStringList* warnings, QString* error)
{
    CascadeBank bank;
    for (qsizetype i = 0; i < settings.cascadeFiles.size(); ++i) {
        const QString& recorded = settings.cascadeFiles[i];
        const QString path = cascadesDir.isEmpty()
            ? recorded
            : QDir(cascadesDir).filePath(QFileInfo(recorded).fileName());
        if (!bank.load(path)) {
            *error = bank.errors().back().message;
            return nullptr;
        }
        const QString sha = fileSha256(path);
        if (sha != settings.cascadeSha256.value(i) && warnings) {
            *warnings << QStringLiteral("%1: not the file the session was recorded with (sha256 "
                                        "%2, recorded %3)")
                             .arg(path, sha, settings.cascadeSha256.value(i));
        }
    }
    return std::make_unique<Detector>(std::move(bank), settings.search, settings.decision);
}

void applySettingsChange(Detector& detector, const TelemetryRow& row)
{
    if (row.settingsChange) {
        detector.setSearchOptions(row.settingsChange->search);
        detector.setDecisionOptions(row.settingsChange->decision);
    }
}

} // namespace tandem
