#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <vector>

#include <QStringList>

#include "control/followloop.h"
#include "detection/detectorfactory.h"
#include "detection/searchoptions.h"
#include "liverun.h"
#include "video/threadedcapture.h"

namespace tandem {

/** @brief What a LiveSource reads and how it detects. */
struct LiveSourceOptions
{
    /** A path or URL as openFrameSource() understands it: an image, a folder, a video, a
     *  session folder (replayed), `camera:N`, `/dev/videoN`, `http://...` (MJPEG). */
    QString input;
    DetectorSpec detector; ///< the window's cascades (in bank order) or BoW model
    SearchOptions search;  ///< tracking on: frames follow each other
    DecisionOptions decision;
    /** Distance profile, filters and controller of the follow loop. */
    FollowOptions follow;
    /** Frames of a source without time stamps (images) shown per second. */
    double stillsPerSecond = 2.0;
};

/**
 * @brief Any frame source live: images, a folder, a video (paced at its own time stamps), a
 *        camera or an MJPEG stream (as fast as it delivers), a recorded session (with its
 *        truth), each frame through the cascades and the follow loop.
 *
 * The run's thread runs the one FollowLoop: a period every 50 ms on the source's clock (a
 * file's time stamps, a live source's wall time), whatever the frame rate. Without a robot the
 * wheels are 0 (a camera standing still); following a robot, its replies come in through
 * addReply() and every period's command goes out through the tick sink, so the estimates the
 * window shows and records are those of the loop that drives.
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

    /**
     * @brief A reply of the robot being followed (any thread).
     * @param ageMs how old its state is (RobotLink::replyLagMs()); -1 when not known
     */
    void addReply(const wifibot::Reply& reply, qint64 ageMs);
    /**
     * @brief Every period from now on goes to @p sink, on the run's thread (robot following);
     *        an empty one ends that. Once this returns, the old sink is not called again.
     */
    void setTickSink(std::function<void(const FollowTick&)> sink);
    /** @brief The live source's capture state (a stall, say); none for files. */
    std::optional<CaptureStatus> captureStatus() const;

protected:
    SessionSettings recordingSettings() const override;

private:
    using Clock = std::chrono::steady_clock;

    QString run(const LiveSourceOptions& options);
    /** Seconds on the loop's clock of a live source (since the run started). */
    double clockS() const;
    /** The settings and replies that came since the last period, into @p loop. */
    void feed(FollowLoop& loop);
    /** A period: to the robot, if following. */
    void sendTick(const FollowTick& tick);
    void recordPeriod(const FollowTick& tick);
    void recordFrame(const LiveFrame& frame, const FollowTick& tick);

    mutable std::mutex m_mutex;
    LiveSourceOptions m_options;
    std::atomic<Clock::rep> m_startedAt{0};
    std::vector<std::pair<wifibot::Reply, double>> m_replies; ///< with their measured time, s
    std::function<void(const FollowTick&)> m_tickSink;
    std::mutex m_sinkMutex; ///< held while the sink runs, so that a new one replaces it cleanly
    std::optional<CaptureStatus> m_captureStatus;
    /** The rate a recording's frames.avi is marked with: the source's own, the stills' pace,
     *  or for a stream the rate measured so far; 0 before the source is open. */
    std::atomic<double> m_fps{0.0};
};

} // namespace tandem
