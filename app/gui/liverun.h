#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <QObject>
#include <QString>

#include "control/agenttracker.h"
#include "control/followcontroller.h"
#include "detection/detectionresult.h"
#include "detection/searchoptions.h"
#include "video/sessionformat.h"

namespace tandem {

class Detector;
class SessionRecorder;

/** @brief One frame of a live run with what the follower made of it. */
struct LiveFrame
{
    cv::Mat image; ///< 8-bit BGR, as the detector saw it
    FrameDetection detection;
    FollowStep step;       ///< the control period the frame arrived in (estimates, command)
    double tS = 0;         ///< time of that period: simulated, or the source's
    bool hasTruth = false; ///< the simulation knows where the leader is
    double trueDistanceCm = 0;
    double trueOffsetCm = 0;
    double trueYawDeg = 0;
    std::optional<double> estimatedYawDeg;
    std::optional<cv::Rect> trueBox; ///< the leader's true box in the image, when visible
    /** What the follow loop measured of the detection (measureDecision()), with a hit. */
    std::optional<FollowMeasurement> measurement;
    /** Several robots: every agent tracked, and the identity followed (-1: none yet). */
    std::vector<TrackedAgent> agents;
    int leaderId = -1;
};

/**
 * @brief A live run on a thread of its own: frames in, detections and estimates out, to the
 *        GUI thread.
 *
 * The newest frame wins: the thread leaves it in a one-frame mailbox and asks the GUI thread
 * to take it; a frame replaced before the GUI took it is counted as dropped, so nothing queues
 * up. frameReady() is emitted on the thread the object lives in (the GUI's). Subclasses say
 * what the thread does (launch()) and how a recording is written.
 */
class LiveRun : public QObject
{
    Q_OBJECT

public:
    explicit LiveRun(QObject* parent = nullptr);
    /** @brief stop(). */
    ~LiveRun() override;

    /** @brief Ends the run and waits for its thread; a recording is closed. */
    void stop();
    /**
     * @brief Asks the run to end and returns at once: the recording is closed, no frame is
     *        handed on any more, and finished() comes when the thread has ended on its own (a
     *        stalled stream's read may hold it for seconds). For the GUI thread, which never
     *        waits on a source.
     */
    void requestStop();
    /** @brief The thread's body has returned (after the end, an error or a stop). */
    bool hasEnded() const { return m_ended.load(); }
    /**
     * @brief For a run whose thread has not ended when the window goes: the thread is let go
     *        and this object is kept (never deleted) for it until the process ends.
     */
    void abandon();
    /** @brief Started and not ended yet (by stop(), the source's end or an error). */
    bool isRunning() const { return m_thread.joinable() && !m_ended.load(); }

    /** @brief Frames the thread produced, frames replaced before the GUI took them. */
    int produced() const { return m_produced.load(); }
    int dropped() const { return m_dropped.load(); }
    /** @brief The detection times of the frames so far (the last 10 000 or more), ms. */
    std::vector<double> detectMs() const;
    /** @brief Why the run ended early, empty if it did not. */
    QString errorString() const;
    /** @brief Thresholds for the next frame on (any thread). */
    void setDecisionOptions(const DecisionOptions& options);
    /** @brief Search settings (scale factor, sizes, tracking) for the next frame on. */
    void setSearchOptions(const SearchOptions& options);
    /** @brief Follow settings (set point, gains, filter, driving) for the next period on. */
    void setFollowOptions(const FollowOptions& options);
    /** @brief The settings in force from the next frame on (what a recording says it used). */
    DecisionOptions decisionOptions() const;
    SearchOptions searchOptions() const;
    /** @brief What the run shows, for titles. */
    virtual QString description() const = 0;

    /**
     * @brief Records from the next frame on into the session folder @p dir (frames.avi,
     *        telemetry.csv, settings.json; see SessionRecorder). The detector starts afresh
     *        at the first recorded frame (full search, empty history) and every later change
     *        of its settings goes into the telemetry at the frame it takes effect, so
     *        `tandem-cli replay DIR --check` detects every frame as the run did.
     * @return false with @p error naming the folder when it cannot be written
     */
    bool startRecording(const QString& dir, QString* error);
    /**
     * @brief Finishes the recording under its final names; stop() does it too.
     * @return false with @p error naming the file when a write failed
     */
    bool stopRecording(QString* error);
    bool isRecording() const;

Q_SIGNALS:
    void frameReady(const tandem::LiveFrame& frame);
    /** Something the user should read that does not end the run (a replay's other cascade). */
    void notice(const QString& message);
    /** Emitted when the run ends (the source's end, stop(), or an error). */
    void finished();

protected:
    /**
     * @brief Runs @p body on the run's thread; what it returns is errorString() (empty for a
     *        clean end), then finished() is emitted.
     * @return false when a run is going already
     */
    bool launch(std::function<QString()> body);
    /** @brief True once stop() was asked for: the body must return soon. */
    bool stopRequested() const { return m_stop.load(); }
    const std::atomic<bool>* stopFlag() const { return &m_stop; }
    /** @brief Hands a frame to the GUI (from the run's thread). */
    void post(LiveFrame frame);
    /** @brief The settings the run starts with (before launch()). */
    void setInitialOptions(const SearchOptions& search, const DecisionOptions& decision);
    /**
     * @brief Before each detection (from the run's thread): applies the settings the GUI
     *        changed since the last call; starts a requested recording at this frame (the
     *        detector reset) and notes settings that changed while recording.
     */
    void applyPendingOptions(Detector& detector);
    /** @brief Emits notice() on the GUI thread (from any thread). */
    void postNotice(const QString& message);
    /** @brief Follow settings the GUI changed since the last call, if any (run's thread). */
    std::optional<FollowOptions> takePendingFollowOptions();
    /** @brief The follow settings the GUI gave last (for a recording's settings). */
    std::optional<FollowOptions> followOptions() const;
    /** @brief settings.json of a recording started now. */
    virtual SessionSettings recordingSettings() const = 0;
    /**
     * @brief Writes to the recording, if one runs (from the run's thread); @p write gets the
     *        recorder and the next step number and returns false on a write error, which ends
     *        the writing (stopRecording() reports it).
     */
    void record(const std::function<bool(SessionRecorder&, int step)>& write);

private:
    void deliver();

    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_ended{false}; ///< the thread's body returned
    mutable std::mutex m_mutex;
    std::optional<LiveFrame> m_mailbox;
    bool m_deliveryPending = false;
    std::vector<double> m_detectMs;
    std::optional<DecisionOptions> m_pendingDecision; ///< set by the GUI, taken by the run
    std::optional<SearchOptions> m_pendingSearch;
    std::optional<FollowOptions> m_pendingFollow;
    std::optional<FollowOptions> m_follow; ///< the last the GUI gave
    DecisionOptions m_decision;            ///< in force from the next frame
    SearchOptions m_search;
    QString m_error;
    std::atomic<int> m_produced{0};
    std::atomic<int> m_dropped{0};

    mutable std::mutex m_recordingMutex;
    std::unique_ptr<SessionRecorder> m_recording;
    std::atomic<bool> m_recordingOn{false}; ///< for isRecording() without the writer's lock
    /** Created, waiting for the next detection to start (nothing written before). */
    bool m_recordingArmed = false;
    DetectionOptions m_recordedOptions; ///< the settings the recording says are in force
    QString m_recordingError;
    int m_recordedSteps = 0;
};

} // namespace tandem

Q_DECLARE_METATYPE(tandem::LiveFrame)
