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
    if (!settings.bowModel.isEmpty()) {
        spec.bowModel = settings.bowModel;
        // The recorded threshold is also the kind's own: search options that name none (the
        // window's, moved during a replay of a BoW recording) keep it.
        spec.bowScoreThreshold = settings.search.scoreThreshold;
        QStringList errors;
        auto kind = loadDetectorKind(spec, &errors);
        if (!kind || !errors.isEmpty()) {
            *error = errors.value(0, QStringLiteral("%1: not loaded").arg(spec.bowModel));
            return nullptr;
        }
        const QString sha = fileSha256(spec.bowModel);
        if (sha != settings.bowModelSha256 && warnings) {
            *warnings << QStringLiteral(
                "%1: not the file the session was recorded with (sha256 %2, recorded %3)")
                             .arg(spec.bowModel, sha, settings.bowModelSha256);
        }
        // Its SVM threshold is the recorded search's (score_threshold), or the model's own.
        return std::make_unique<Detector>(std::move(kind), settings.search, settings.decision);
    }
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

void setSessionDetector(SessionSettings* settings, const DetectorSpec& spec)
{
    settings->cascadeFiles.clear();
    settings->cascadeSha256.clear();
    settings->bowModel.clear();
    settings->bowModelSha256.clear();
    if (!spec.bowModel.isEmpty()) {
        settings->bowModel = QFileInfo(spec.bowModel).absoluteFilePath();
        settings->bowModelSha256 = fileSha256(settings->bowModel);
        if (!settings->search.scoreThreshold && spec.bowScoreThreshold) {
            settings->search.scoreThreshold = spec.bowScoreThreshold; // what replay must use
        }
        return;
    }
    QStringList files = spec.cascadeFiles;
    if (!spec.cascadesDir.isEmpty()) {
        // The folder's cascades as the bank loads them (CascadeBank::loadDirectory()).
        QStringList errors;
        if (const auto kind
            = loadDetectorKind(DetectorSpec::ofCascades({}, spec.cascadesDir), &errors)) {
            QStringList inDir;
            for (int i = 0; i < kind->size(); ++i) {
                inDir << kind->info(i).path;
            }
            files = inDir + files;
        }
    }
    for (const QString& file : files) {
        settings->cascadeFiles << QFileInfo(file).absoluteFilePath();
        settings->cascadeSha256 << fileSha256(file);
    }
}

void applySettingsChange(Detector& detector, const TelemetryRow& row)
{
    if (row.settingsChange) {
        detector.setSearchOptions(row.settingsChange->search);
        detector.setDecisionOptions(row.settingsChange->decision);
    }
}

} // namespace tandem
