#pragma once

#include <memory>
#include <vector>

#include <opencv2/videoio.hpp>

#include "video/framesource.h"
#include "video/sessionformat.h"

namespace tandem {

/**
 * @brief A recorded session folder played back: the frames of frames.avi, each with its
 *        telemetry row, in step; pause, single step and seek.
 *
 * read() gives the next frame and makes it current (row() is its telemetry). While paused,
 * read() gives the current frame again; step() moves on by one frame whether paused or not.
 * seek() and seekToTime() choose the frame the next read() or step() gives. Every decoded frame
 * is checked against the hash its row recorded, so a replay either gives the recorded pixels or
 * fails naming the frame.
 */
class ReplaySource final : public FrameSource
{
public:
    /** @brief True when @p dir looks like a session folder (it holds telemetry.csv). */
    static bool isSessionFolder(const QString& dir);

    /**
     * @brief Opens a session folder: settings.json, the whole telemetry.csv, frames.avi.
     * @return null with @p error naming the file and line or field on failure
     */
    static std::unique_ptr<ReplaySource> open(const QString& dir, QString* error);

    bool read(Frame& frame) override;
    QString errorString() const override { return m_error; }
    QString description() const override;
    /** @brief The recording's own rate (settings.json's fps). */
    double nominalFps() const override { return m_settings.fps; }

    /** @brief Moves to the next frame and gives it, paused or not; false at the end. */
    bool step(Frame& frame);
    void setPaused(bool paused) { m_paused = paused; }
    bool isPaused() const { return m_paused; }
    /** @brief The next read() or step() gives frame @p index; false when out of range. */
    bool seek(int index);
    /**
     * @brief The next read() or step() gives the last frame whose step time is at most
     *        @p timeS (the first frame when @p timeS is earlier); false without frames.
     */
    bool seekToTime(double timeS);

    int frameCount() const { return int(m_frameRows.size()); }
    /** @brief The telemetry row of the current frame; null before the first read(). */
    const TelemetryRow* row() const;
    /** @brief Every telemetry row, frames' and frameless steps', in file order. */
    const std::vector<TelemetryRow>& rows() const { return m_rows; }
    /** @brief The telemetry row of frame @p index. */
    const TelemetryRow& rowOfFrame(int index) const { return m_rows[m_frameRows[index]]; }
    const SessionSettings& settings() const { return m_settings; }
    const QString& folder() const { return m_dir; }

private:
    ReplaySource() = default;
    bool decode(int index, cv::Mat* image);
    bool reopen();

    QString m_dir;
    QString m_framesPath;
    SessionSettings m_settings;
    std::vector<TelemetryRow> m_rows;
    std::vector<int> m_frameRows; ///< row of each frame
    cv::VideoCapture m_capture;
    int m_decoderNext = 0; ///< frame the capture decodes next
    int m_next = 0;        ///< frame the next read() or step() gives
    int m_current = -1;
    Frame m_currentFrame;
    bool m_paused = false;
    QString m_error;
};

} // namespace tandem
