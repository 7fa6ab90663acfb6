#pragma once

#include <optional>

#include <QString>

#include "estimation/distancemodel.h"

namespace tandem {

/**
 * @brief Writes @p profile (and, when given, the fit's figures) as JSON to @p path, through a
 *        temporary file renamed into place:
 *        `{"a1": ..., "b1": ..., "a2": ..., "b2": ..., "samples": n, "rms_residual_cm": ...}`.
 */
bool saveDistanceProfile(const QString& path, const DistanceProfile& profile,
    const CalibrationResult* fit, int samples, QString* error);

/** @brief Reads a profile written by saveDistanceProfile(); the error names file and field. */
std::optional<DistanceProfile> loadDistanceProfile(const QString& path, QString* error);

} // namespace tandem
