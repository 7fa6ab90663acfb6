#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "video/framesource.h"

namespace tandem {

/** @brief How a ThreadedCapture watches its source. */
struct ThreadedCaptureOptions
{
    /** No new frame for this long (ms) while the source has neither ended nor failed: stalled. */
    int stallTimeoutMs = 1000;
};

/** @brief Where a ThreadedCapture's source is. */
enum class CaptureState
{
    Starting, ///< no frame yet, and not for longer than the stall timeout
    Running,  ///< frames come
    Stalled,  ///< no new frame for longer than the stall timeout; may recover
    Ended,    ///< the source ended cleanly (a file's last frame)
    Failed    ///< the source failed; the message is its error
};

/** @brief `starting`, `running`, `stalled`, `ended`, `failed`. */
const char* captureStateName(CaptureState state);

/** @brief A snapshot of a ThreadedCapture's state and counters. */
struct CaptureStatus
{
    CaptureState state = CaptureState::Starting;
    QString message;             ///< the error, the stall (naming the source and how long)...
    std::uint64_t captured = 0;  ///< frames the source gave
    std::uint64_t delivered = 0; ///< frames taken by latest(), waitForNext() or read()
    std::uint64_t dropped = 0;   ///< frames replaced by a newer one before anyone took them
    std::uint64_t stalls = 0;    ///< stalls the source recovered from
    int msSinceLastFrame = 0;    ///< since the newest frame (or the start)
};

/**
 * @brief Runs a FrameSource on its own thread and keeps only its newest frame.
 *
 * The capture thread reads the source as fast as it gives frames and puts each into a one-slot
 * mailbox: a frame nobody took before the next one arrived is dropped and counted, so a slow
 * consumer always gets the newest frame and nothing queues up (captured = delivered + dropped,
 * plus at most the one frame waiting). A source that gives no frame for
 * ThreadedCaptureOptions::stallTimeoutMs is reported as Stalled, distinct from Ended (a clean
 * end) and Failed (an error, with the source's message); a stalled source that delivers again
 * is Running again and the stall is counted.
 *
 * As a FrameSource, read() waits for the next new frame through any stall and returns false
 * only at the end or on failure. Live sources (stream URLs, cameras) are read through it; files
 * are better read in order, without it.
 */
class ThreadedCapture final : public FrameSource
{
public:
    /** @brief Starts capturing from @p source at once. */
    explicit ThreadedCapture(
        std::unique_ptr<FrameSource> source, ThreadedCaptureOptions options = {});
    /** @brief stop(). */
    ~ThreadedCapture() override;

    ThreadedCapture(const ThreadedCapture&) = delete;
    ThreadedCapture& operator=(const ThreadedCapture&) = delete;

    /**
     * @brief Asks the capture thread to finish and waits for it; a read in progress is waited
     *        for (a stream's own read timeout bounds it).
     */
    void stop();

    /** @brief The newest frame not yet taken, without waiting. */
    std::optional<Frame> latest();

    /**
     * @brief Waits at most @p timeoutMs for a frame not yet taken.
     * @return true with @p frame set; false on timeout, at the end or on failure (status())
     */
    bool waitForNext(Frame& frame, int timeoutMs);

    CaptureStatus status() const;

    bool read(Frame& frame) override;
    QString errorString() const override;
    QString description() const override;
    double nominalFps() const override { return m_nominalFps; }

private:
    using Clock = std::chrono::steady_clock;
    void run();
    CaptureStatus statusLocked(Clock::time_point now) const;
    bool takeLocked(Frame& frame);

    std::unique_ptr<FrameSource> m_source;
    const ThreadedCaptureOptions m_options;
    const QString m_description;
    const double m_nominalFps; ///< read before the capture thread starts

    mutable std::mutex m_mutex;
    std::condition_variable m_changed;
    std::optional<Frame> m_mailbox;
    CaptureState m_finalState = CaptureState::Running; ///< Ended or Failed once finished
    bool m_finished = false;
    bool m_stopRequested = false;
    bool m_stopped = false; ///< finished because stop() asked
    QString m_error;
    std::uint64_t m_captured = 0;
    std::uint64_t m_delivered = 0;
    std::uint64_t m_dropped = 0;
    std::uint64_t m_stalls = 0;
    Clock::time_point m_lastFrameAt;

    std::thread m_thread;
};

} // namespace tandem
