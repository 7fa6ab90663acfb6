#pragma once

#include <memory>

#include <QString>
#include <QStringList>

#include "video/sessionformat.h"

namespace tandem {

class Detector;

struct DetectorSpec;

/**
 * @brief The detector a session was recorded with: its cascade files in bank order (or its
 *        BoW model) and its search and decision settings, for `tandem-cli replay` and a replay
 *        in the window.
 * @param cascadesDir when not empty, the recorded cascades' names are looked up in this folder
 * @param warnings gets a line per file that is not the one recorded (another SHA-256)
 * @return null with @p error naming the file that does not load
 */
std::unique_ptr<Detector> sessionDetector(const SessionSettings& settings,
    const QString& cascadesDir, QStringList* warnings, QString* error);

/**
 * @brief Names the detector of @p spec in @p settings (settings.json's `cascades` or
 *        `bow_model`), each file absolute with its SHA-256; a BoW spec's score threshold goes
 *        into search.scoreThreshold unless the search options name one already.
 */
void setSessionDetector(SessionSettings* settings, const DetectorSpec& spec);

/**
 * @brief A recorded frame's settings change (`settings_change`), applied before the frame is
 *        detected, as the recording did; nothing without one.
 */
void applySettingsChange(Detector& detector, const TelemetryRow& row);

} // namespace tandem
