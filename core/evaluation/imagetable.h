#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include <QString>
#include <QStringList>

#include "detection/decision.h"
#include "detection/detectorfactory.h"
#include "detection/searchoptions.h"

namespace tandem {

/** @brief One still image of an ImageTable: what each cascade found and what was decided. */
struct ImageTableRow
{
    QString path;
    QString error;               ///< why the image could not be read; empty when it was
    std::vector<int> neighbours; ///< per cascade, in ImageTable::cascades order
    std::vector<int> rawHits;    ///< per cascade
    Decision decision;
    double detectMs = 0;
};

/**
 * @brief The paper's Fig. 15a on still images: every cascade of a bank on each image, its
 *        neighbour count, and which cascade was selected and whether it was a hit.
 */
struct ImageTable
{
    QStringList cascades; ///< names, in bank order
    std::vector<ImageTableRow> rows;

    /**
     * @brief CSV: `image,file,` one neighbours column per cascade (named after it), then
     *        `selected,hit,view_class,error`; `selected` is the cascade's name or empty, `hit`
     *        0 or 1. An unreadable image has empty counts and its error.
     */
    QString csv() const;
};

/**
 * @brief Loads the detector @p spec names (cascades or a BoW model, loadDetectorKind()) and
 *        runs it on each of @p images in turn, each image on its own (the detector reset: no
 *        tracking, no history).
 * @param progress called after each image with (done, total); may be empty
 * @param cancel when set (from any thread) the run stops after the current image, returning
 *        false with @p error empty; may be null
 * @param error set to the cascades' load errors when none loads
 * @return false when no cascade loads or when cancelled; an unreadable image is a row with its
 *         error, not a failure
 */
bool runImageTable(const DetectorSpec& spec, const QStringList& images, const SearchOptions& search,
    const DecisionOptions& decision, ImageTable* table, QString* error,
    const std::function<void(int, int)>& progress = {}, const std::atomic<bool>* cancel = nullptr);

} // namespace tandem
