#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include "detection/detectionresult.h"
#include "detection/searchoptions.h"

namespace tandem {

/**
 * @brief The files of a recorded session folder (README "Recording and replay").
 *
 * `frames.avi` (FFV1, lossless: replay decodes the very pixels the detector saw),
 * `telemetry.csv` (one row per frame, and one per control step without a frame) and
 * `settings.json` (what the run was made with). While recording, the video and the CSV are
 * written under the part names and renamed when the recording closes; settings.json is
 * written whole through a temporary name.
 */
namespace session {
inline constexpr char kFramesFile[] = "frames.avi";
inline constexpr char kFramesPartFile[] = "frames.part.avi";
inline constexpr char kTelemetryFile[] = "telemetry.csv";
inline constexpr char kTelemetryPartFile[] = "telemetry.csv.part";
inline constexpr char kSettingsFile[] = "settings.json";
/** The codec of frames.avi: FFV1, lossless and intra-only, read back bit-exact. */
inline constexpr char kFramesFourcc[] = "FFV1";
/** settings.json's `format`, raised when a file of an older layout can no longer be read. */
inline constexpr int kFormatVersion = 1;
} // namespace session

/**
 * @brief What the detection core made of one frame, as telemetry.csv keeps it: enough to tell
 *        whether a second run over the same frames decided the same.
 */
struct TelemetryDetection
{
    QString search;                 ///< `full` or `tracking`
    int selected = -1;              ///< cascade with the most neighbours, -1 none
    bool hit = false;               ///< the decision
    QString viewClass;              ///< viewClassName(), `unknown` without a hit
    std::optional<cv::Rect> window; ///< the decided location, when hit
    /** Per cascade in bank order: raw hits and neighbours. */
    std::vector<std::pair<int, int>> cascadeHits;

    bool operator==(const TelemetryDetection&) const = default;
};

/** @brief The detector's settings that decide what it finds (settings.json's `search` and
 *         `decision`). */
struct DetectionOptions
{
    SearchOptions search;
    DecisionOptions decision;

    bool operator==(const DetectionOptions&) const = default;
};

/** @brief The telemetry fields of @p detection. */
TelemetryDetection telemetryDetection(const FrameDetection& detection);

/** @brief One line of telemetry.csv; a frame's row or a control step's row without a frame. */
struct TelemetryRow
{
    double tS = 0;               ///< session time of the control step (s)
    int step = 0;                ///< control step, 0-based
    int frame = -1;              ///< index of the frame in frames.avi, -1 for a step without one
    double frameTimeS = 0;       ///< capture time of the frame (s), 0 without one
    std::uint64_t frameHash = 0; ///< frameHash() of the frame's pixels, 0 without one
    int leftCommand = 0;         ///< command sent, ticks per 50 ms (signed)
    int rightCommand = 0;
    std::int64_t leftOdometry = 0; ///< cumulative odometry ticks of the reply read
    std::int64_t rightOdometry = 0;
    std::optional<TelemetryDetection> detection; ///< empty without a frame or without detecting
    std::optional<double> rawDistanceCm;         ///< the step's measurement, if it had one
    std::optional<double> rawOffsetCm;
    std::optional<double> ekfDistanceCm;
    std::optional<double> ekfOffsetCm;
    std::optional<double> trueDistanceCm; ///< simulated runs only
    std::optional<double> trueOffsetCm;
    /**
     * The detector's settings changed while recording: in force from this frame on (before it
     * was detected). `settings_change`, written on a frame's row only.
     */
    std::optional<DetectionOptions> settingsChange;
};

/** @brief telemetry.csv's first line (no newline). */
QString telemetryHeader();
/** @brief The first line of recordings made before `settings_change` existed (still read). */
QString telemetryHeaderWithoutSettings();

/** @brief @p row as one CSV line (no newline), in telemetryHeader()'s columns. */
QString formatTelemetryRow(const TelemetryRow& row);

/**
 * @brief Parses one line of telemetry.csv.
 * @param withSettings the line has the `settings_change` column (telemetryHeader()), not
 *        telemetryHeaderWithoutSettings()'s columns
 * @param error set to `field 'NAME': 'VALUE' is not ...` (or the field count) on failure
 */
std::optional<TelemetryRow> parseTelemetryRow(
    const QString& line, QString* error, bool withSettings = true);

/**
 * @brief Reads a whole telemetry.csv.
 * @param error names @p path, the line number and the field on failure
 */
bool readTelemetry(const QString& path, std::vector<TelemetryRow>* rows, QString* error);

/** @brief 64-bit FNV-1a over the pixels (rows in order, no padding), never 0 for a frame. */
std::uint64_t frameHash(const cv::Mat& image);

/**
 * @brief settings.json: what a session was recorded with, enough to detect again as it did.
 */
struct SessionSettings
{
    int format = session::kFormatVersion;
    QString source;            ///< what produced the frames (`follow --sim`, a URL...)
    QStringList cascadeFiles;  ///< in bank order, absolute paths
    QStringList cascadeSha256; ///< hex, one per file
    /** A BoW model (`bow_model.file`, absolute) instead of cascades; its SVM threshold is
     *  search.scoreThreshold. Empty for a cascade recording. */
    QString bowModel;
    QString bowModelSha256; ///< hex
    SearchOptions search;
    DecisionOptions decision;
    double fps = 15.0; ///< nominal frame rate of frames.avi
    QJsonObject run;   ///< the producer's own settings (follow options...), kept as they are
};

/** @brief Hex SHA-256 of a file's bytes; empty when it cannot be read. */
QString fileSha256(const QString& path);

/** @brief Writes @p settings to @p path atomically (QSaveFile). */
bool saveSessionSettings(const QString& path, const SessionSettings& settings, QString* error);

/**
 * @brief Reads settings.json.
 * @param error names @p path and the field (`search.scale_factor`) on failure
 */
std::optional<SessionSettings> loadSessionSettings(const QString& path, QString* error);

} // namespace tandem
