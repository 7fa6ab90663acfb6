#pragma once

#include <QString>
#include <QStringList>

#include "detection/detectionresult.h"
#include "evaluation/datasetevaluation.h"

namespace tandem {

/**
 * @brief The decision line under the cascade table: the hit, or why there is none.
 *
 * A frame is a hit when the selected cascade's neighbours exceed min_neighbours AND its share
 * of the recent frames exceeds min_percentage (DecisionMaker). Without a hit the line shows both
 * conditions with their values and says which one failed, e.g. "No hit: best is wifi_all.
 * Neighbours 17 > 3: passed. Share of the recent frames 40 % > 50 %: failed."
 *
 * @param names the cascades' names in bank order (an index stands in for a missing name)
 * @param options the thresholds the decision was made with
 */
QString decisionText(
    const FrameDetection& detection, const QStringList& names, const DecisionOptions& options);

/**
 * @brief A dataset's counts as the docks show them: "TP 7, FP 0, FN 1, TN 3: precision 1.000,
 *        recall 0.875, F 0.933 (min_neighbours 3, min_percentage 50 %)".
 */
QString countsText(const DetectionCounts& counts, const DecisionOptions& options);

} // namespace tandem
