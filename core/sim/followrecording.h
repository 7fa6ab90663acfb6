#pragma once

#include <QJsonObject>
#include <QString>

#include "sim/followsimulation.h"
#include "video/sessionformat.h"

namespace tandem {

class SessionRecorder;

/**
 * @brief settings.json of a recorded follow run: the cascades of @p options with their
 *        SHA-256, the search and decision settings, the frame rate and the follow options.
 * @param source what made the run (`tandem-cli follow --sim`, `tandem`)
 * @param extra the producer's own fields, added to `run` (trajectory, filter, profile...)
 */
SessionSettings followSessionSettings(
    const FollowSimulationOptions& options, const QString& source, const QJsonObject& extra);

/** @brief A period of a follow run as a telemetry row (the frame's own fields left empty). */
TelemetryRow followTelemetry(const FollowSimulationRow& row, int step);

/**
 * @brief Records one period of a follow run: every frame that arrived in it with the period's
 *        telemetry, or a row of its own for a period without a frame.
 * @return false on a write error (SessionRecorder::errorString() names the file)
 */
bool recordFollowRow(SessionRecorder& recorder, const FollowSimulationRow& row, int step);

} // namespace tandem
