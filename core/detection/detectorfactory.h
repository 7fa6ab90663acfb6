#pragma once

#include <memory>
#include <optional>

#include <QString>
#include <QStringList>

#include "detection/detectorkind.h"
#include "detection/searchoptions.h"

namespace tandem {

class Detector;

/**
 * @brief What the user named to detect with: cascade files, a cascade folder (every `*.xml`,
 *        sorted by name), or both (the folder's first); or a BoW model (`--detector bow
 *        --model MODEL.yml`).
 */
struct DetectorSpec
{
    QStringList cascadeFiles;
    QString cascadesDir;
    QString bowModel; ///< a SIFT + Bag-of-Words + SVM model (train-bow's), instead of cascades
    /** The BoW model's SVM threshold instead of the one it was trained with. */
    std::optional<double> bowScoreThreshold;

    /** @brief Cascade files and (or) a cascade folder. */
    static DetectorSpec ofCascades(const QStringList& files, const QString& dir = {})
    {
        DetectorSpec spec;
        spec.cascadeFiles = files;
        spec.cascadesDir = dir;
        return spec;
    }
    /** @brief The five Wifibot cascades of @p dir in the paper's order (wifiCascadeNames()). */
    static DetectorSpec wifiCascades(const QString& dir);
    /** @brief This spec, or wifiCascades(@p dir) when it names nothing. */
    DetectorSpec orWifiCascades(const QString& dir) const
    {
        return isEmpty() ? wifiCascades(dir) : *this;
    }
    bool isEmpty() const
    {
        return cascadeFiles.isEmpty() && cascadesDir.isEmpty() && bowModel.isEmpty();
    }
    /**
     * @brief The decision this kind is read with by default: the paper's for cascades; for a
     *        BoW model the thesis's (any window above the SVM threshold, no history):
     *        min_neighbours 0, min_percentage 0.
     */
    DecisionOptions defaultDecision() const
    {
        DecisionOptions d;
        if (!bowModel.isEmpty()) {
            d.minNeighbours = 0;
            d.minPercentage = 0;
        }
        return d;
    }
    bool operator==(const DetectorSpec&) const = default;

    /** @brief `bow` or `cascades`. */
    QString kindName() const
    {
        return bowModel.isEmpty() ? QStringLiteral("cascades") : QStringLiteral("bow");
    }
};

/**
 * @brief The one place a detector kind is built from what the user named, for every caller
 *        (the CLI's commands, the window, the follow loops, evaluation, replay).
 * @param errors gets one line per file that does not load (naming it and why); the files that
 *        load are kept
 * @return null when nothing loads (@p errors says why)
 */
std::unique_ptr<DetectorKind> loadDetectorKind(const DetectorSpec& spec, QStringList* errors);

/**
 * @brief A detector of what @p spec names, all of it or nothing.
 * @return null with @p error (every file that does not load, one per line) on failure
 */
std::unique_ptr<Detector> makeDetector(const DetectorSpec& spec, const SearchOptions& search,
    const DecisionOptions& decision, QString* error);

} // namespace tandem
