#include "video/sessiondetector.h"

#include <QDir>
#include <QFileInfo>

#include "detection/detector.h"
#include "detection/detectorfactory.h"

namespace tandem {

std::unique_ptr<Detector> sessionDetector(const SessionSettings& settings,
    const QString& cascadesDir, QStringList* warnings, QString* error)
{
    DetectorSpec spec;
    for (const QString& recorded : settings.cascadeFiles) {
        spec.cascadeFiles << (cascadesDir.isEmpty()
                ? recorded
                : QDir(cascadesDir).filePath(QFileInfo(recorded).fileName()));
    }
    if (!spec.cascadeFiles.isEmpty()) {
        // The first that does not load is the one to name.
        QStringList errors;
        auto kind = loadDetectorKind(spec, &errors);
        if (!kind || !errors.isEmpty()) {
            *error = errors.first();
            return nullptr;
        }
        for (qsizetype i = 0; i < spec.cascadeFiles.size(); ++i) {
            const QString& path = spec.cascadeFiles[i];
            const QString sha = fileSha256(path);
            if (sha != settings.cascadeSha256.value(i) && warnings) {
                *warnings << QStringLiteral(
                    "%1: not the file the session was recorded with (sha256 %2, recorded %3)")
                                 .arg(path, sha, settings.cascadeSha256.value(i));
            }
        }
        return std::make_unique<Detector>(std::move(kind), settings.search, settings.decision);
    }
    *error = QStringLiteral("no cascade recorded");
    return nullptr;
}

void applySettingsChange(Detector& detector, const TelemetryRow& row)
{
    if (row.settingsChange) {
        detector.setSearchOptions(row.settingsChange->search);
        detector.setDecisionOptions(row.settingsChange->decision);
    }
}

} // namespace tandem
