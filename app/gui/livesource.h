#pragma once

#include <atomic>

#include <mutex>

#include <QStringList>

#include "detection/searchoptions.h"
#include "liverun.h"

namespace tandem {

/** @brief What a LiveSource reads and how it detects. */
struct LiveSourceOptions
{
    /** A path or URL as openFrameSource() understands it: an image, a folder, a video, a
     *  session folder (replayed), `camera:N`, `/dev/videoN`, `http://...` (MJPEG). */
    QString input;
    QStringList cascadeFiles; ///< the bank, in order
    SearchOptions search;     ///< tracking on: frames follow each other
    DecisionOptions decision;
    /** Distance profile and filters for the estimates; nothing is driven. */
    FollowOptions follow;
    /** Frames of a source without time stamps (images) shown per second. */
    double stillsPerSecond = 2.0;
};

/**
 * @brief Any frame source live: images, a folder, a video (paced at its own time stamps), a
 *        camera or an MJPEG stream (as fast as it delivers), a recorded session (with its
 *        truth), each frame through the cascades and the estimates.
 *
 * The estimates are those of a follower standing still (no odometry): the raw, median +
 * MaxChange and EKF distance and offset of what the camera sees.
 */
class LiveSource final : public LiveRun
{
    Q_OBJECT

public:
    explicit LiveSource(QObject* parent = nullptr);
    ~LiveSource() override;

    /**
     * @brief Opens the source on the run's thread (a stream may take seconds) and runs it;
     *        an input that cannot be opened ends the run with errorString() naming it.
     * @return false when it is already running
     */
    bool start(LiveSourceOptions options);

    QString description() const override;

protected:
    SessionSettings recordingSettings() const override;

private:
    QString run(const LiveSourceOptions& options);
    void recordFrame(const LiveFrame& frame);

    mutable std::mutex m_mutex;
    LiveSourceOptions m_options;
    /** The rate a recording's frames.avi is marked with: the source's own, the stills' pace,
     *  or for a stream the rate measured so far; 0 before the source is open. */
    std::atomic<double> m_fps{0.0};
};

} // namespace tandem
