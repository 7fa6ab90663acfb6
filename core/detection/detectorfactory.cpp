#include "detection/detectorfactory.h"

#include <QDir>
#include <QFileInfo>

#include "bow/bowkind.h"
#include "detection/cascadebank.h"
#include "detection/detector.h"
#include "detection/viewclass.h"

namespace tandem {

DetectorSpec DetectorSpec::wifiCascades(const QString& dir)
{
    DetectorSpec spec;
    for (const QString& name : wifiCascadeNames()) {
        spec.cascadeFiles
            << QFileInfo(QDir(dir).filePath(name + QStringLiteral(".xml"))).absoluteFilePath();
    }
    return spec;
}

std::unique_ptr<DetectorKind> loadDetectorKind(const DetectorSpec& spec, QStringList* errors)
{
    if (!spec.bowModel.isEmpty()) {
        if (!spec.cascadeFiles.isEmpty() || !spec.cascadesDir.isEmpty()) {
            *errors << QStringLiteral("a BoW model and cascades cannot be combined in one "
                                      "detector: name one or the other");
            return nullptr;
        }
        QString error;
        std::optional<BowModel> model = BowModel::load(spec.bowModel, &error);
        if (!model) {
            *errors << error;
            return nullptr;
        }
        auto kind = std::make_unique<BowKind>(std::move(*model), spec.bowModel);
        if (spec.bowScoreThreshold) {
            kind->setScoreThreshold(*spec.bowScoreThreshold);
        }
        return kind;
    }
    CascadeBank bank;
    if (!spec.cascadesDir.isEmpty()) {
        bank.loadDirectory(spec.cascadesDir);
    }
    bank.load(spec.cascadeFiles);
    for (const CascadeLoadError& e : bank.errors()) {
        *errors << e.message;
    }
    if (bank.isEmpty()) {
        if (errors->isEmpty()) {
            *errors << QStringLiteral("no cascade given");
        }
        return nullptr;
    }
    return std::make_unique<CascadeKind>(std::move(bank));
}

std::unique_ptr<Detector> makeDetector(const DetectorSpec& spec, const SearchOptions& search,
    const DecisionOptions& decision, QString* error)
{
    QStringList errors;
    std::unique_ptr<DetectorKind> kind = loadDetectorKind(spec, &errors);
    if (!kind || !errors.isEmpty()) {
        *error = errors.join(QLatin1Char('\n'));
        return nullptr;
    }
    return std::make_unique<Detector>(std::move(kind), search, decision);
}

} // namespace tandem
