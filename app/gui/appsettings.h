#pragma once

#include <QString>
#include <QStringList>

#include "control/followcontroller.h"
#include "detection/searchoptions.h"

class QSettings;

namespace tandem::appsettings {

/** @name The QSettings keys of the GUI, all of them (QSettings in the organisation "Tandem"). */
///@{
inline constexpr const char* kGeometry = "window/geometry";
inline constexpr const char* kState = "window/state"; ///< docks and tool bars
inline constexpr const char* kMinNeighbours = "thresholds/min_neighbours";
inline constexpr const char* kMinPercentage = "thresholds/min_percentage";
inline constexpr const char* kHistoryLength = "thresholds/history_length";
inline constexpr const char* kHistoryCount = "thresholds/history_count";
inline constexpr const char* kScaleFactor = "search/scale_factor";
inline constexpr const char* kMinWidth = "search/min_width_px";
inline constexpr const char* kTrackingMargin = "search/tracking_margin";
inline constexpr const char* kAutoGain = "search/auto_gain";
inline constexpr const char* kEqualize = "search/equalize_histogram";
inline constexpr const char* kSetPoint = "follow/set_point_cm";
inline constexpr const char* kDistanceGain = "follow/distance_gain";
inline constexpr const char* kBearingGain = "follow/bearing_gain";
inline constexpr const char* kFilter = "follow/filter";
inline constexpr const char* kHeading = "follow/heading";
inline constexpr const char* kLanguage = "ui/language";           ///< en, hr or fr; empty: system's
inline constexpr const char* kRecordingsDir = "recording/folder"; ///< where Record puts sessions
inline constexpr const char* kLastSource = "sources/last";        ///< the last path or URL opened
inline constexpr const char* kRobotHost = "robot/host";           ///< the Wifibot last connected to
inline constexpr const char* kRobotPort = "robot/port";
///@}

/** @brief The interface languages: codes (`en`, `hr`, `fr`), in menu order. */
QStringList languages();
/** @brief A language's name in that language (`Hrvatski`). */
QString languageName(const QString& code);
/** @brief The language to load: @p commandLine if given, else the saved one, else the system's. */
QString chooseLanguage(const QSettings& settings, const QString& commandLine);

/** @brief Saved thresholds over @p defaults (out-of-range values are ignored). */
DecisionOptions loadDecision(const QSettings& settings, DecisionOptions defaults = {});
void saveDecision(QSettings& settings, const DecisionOptions& options);

/** @brief Saved scale factor, minimum width, tracking margin, auto gain and equalisation over
 *         @p defaults. */
SearchOptions loadSearch(const QSettings& settings, SearchOptions defaults = {});
void saveSearch(QSettings& settings, const SearchOptions& options);

/** @brief Saved set point, gains and filter over @p defaults. */
FollowOptions loadFollow(const QSettings& settings, FollowOptions defaults);
void saveFollow(QSettings& settings, const FollowOptions& options);

/** @brief Where recordings go: the saved folder, else Videos/Tandem (or ~/Tandem). */
QString recordingsDir(const QSettings& settings);

} // namespace tandem::appsettings
