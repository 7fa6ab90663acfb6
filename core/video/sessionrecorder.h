#pragma once

#include <memory>
#include <optional>

#include <opencv2/videoio.hpp>

#include <QFile>
#include <QString>

#include "video/sessionformat.h"

namespace tandem {

/**
 * @brief Writes a session folder: frames.avi (FFV1, lossless), telemetry.csv, settings.json.
 *
 * settings.json is written whole (through a temporary name) when the recorder is created. The
 * frames and the telemetry go to `frames.part.avi` and `telemetry.csv.part`, the telemetry
 * flushed after every row; close() renames them to their final names, so a folder with
 * telemetry.csv holds a finished recording and one with only the part files an interrupted one.
 */
class SessionRecorder final
{
public:
    /**
     * @brief Starts a recording in @p dir (created when missing).
     * @return null with @p error naming the folder or file when @p dir already holds a session
     *         or cannot be written
     */
    static std::unique_ptr<SessionRecorder> create(
        const QString& dir, const SessionSettings& settings, QString* error);

    ~SessionRecorder();
    SessionRecorder(const SessionRecorder&) = delete;
    SessionRecorder& operator=(const SessionRecorder&) = delete;

    /**
     * @brief Appends a frame to frames.avi and its row to the telemetry.
     *
     * Sets the row's `frame` (the next index) and `frameHash` itself. Every frame must have the
     * first frame's size and type (8-bit BGR or grey).
     */
    bool addFrame(const cv::Mat& image, TelemetryRow row);
    /** @brief Appends a row without a frame (a control step in which none arrived). */
    bool addRow(const TelemetryRow& row);
    /**
     * @brief The detector's settings changed: the next frame's row carries them
     *        (`settings_change`), so a replay applies them at that frame.
     */
    void noteSettingsChange(const DetectionOptions& options) { m_settingsChange = options; }

    /** @brief Finishes both files and gives them their final names. */
    bool close();

    int frameCount() const { return m_frames; }
    const QString& errorString() const { return m_error; }

private:
    explicit SessionRecorder(QString dir, double fps);
    bool writeRow(const TelemetryRow& row);

    QString m_dir;
    double m_fps;
    QFile m_telemetry;
    cv::VideoWriter m_writer;
    cv::Size m_frameSize;
    int m_frameType = -1;
    int m_frames = 0;
    bool m_closed = false;
    std::optional<DetectionOptions> m_settingsChange; ///< for the next frame's row
    QString m_error;
};

} // namespace tandem
