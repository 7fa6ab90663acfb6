#include "video/threadedcapture.h"

namespace tandem {

const char* captureStateName(CaptureState state)
{
    switch (state) {
    case CaptureState::Starting:
        return "starting";
    case CaptureState::Running:
        return "running";
    case CaptureState::Stalled:
        return "stalled";
    case CaptureState::Ended:
        return "ended";
    case CaptureState::Failed:
        return "failed";
    }
    return "unknown";
}

ThreadedCapture::ThreadedCapture(
    std::unique_ptr<FrameSource> source, ThreadedCaptureOptions options)
    : m_source(std::move(source))
    , m_options(options)
    , m_description(m_source->description())
    , m_nominalFps(m_source->nominalFps())
    , m_lastFrameAt(Clock::now())
{
    m_thread = std::thread([this] { run(); });
}

ThreadedCapture::~ThreadedCapture()
{
    stop();
}

void ThreadedCapture::stop()
{
    {
        const std::lock_guard lock(m_mutex);
        m_stopRequested = true;
    }
    if (m_thread.joinable()) {
        m_thread.join();
    }
}

void ThreadedCapture::run()
{
    for (;;) {
        {
            const std::lock_guard lock(m_mutex);
            if (m_stopRequested) {
                break;
            }
        }
        Frame frame;
        const bool ok = m_source->read(frame);
        const Clock::time_point now = Clock::now();
        const std::lock_guard lock(m_mutex);
        if (!ok) {
            m_error = m_source->errorString();
            m_finalState = m_error.isEmpty() ? CaptureState::Ended : CaptureState::Failed;
            m_finished = true;
            m_changed.notify_all();
            return;
        }
        if (m_mailbox) {
            ++m_dropped;
        }
        if (m_captured > 0
            && now - m_lastFrameAt > std::chrono::milliseconds(m_options.stallTimeoutMs)) {
            ++m_stalls;
        }
        m_mailbox = std::move(frame);
        ++m_captured;
        m_lastFrameAt = now;
        m_changed.notify_all();
    }
    const std::lock_guard lock(m_mutex);
    m_finalState = CaptureState::Ended;
    m_finished = true;
    m_stopped = true;
    m_changed.notify_all();
}

bool ThreadedCapture::takeLocked(Frame& frame)
{
    if (!m_mailbox) {
        return false;
    }
    frame = std::move(*m_mailbox);
    m_mailbox.reset();
    ++m_delivered;
    return true;
}

std::optional<Frame> ThreadedCapture::latest()
{
    const std::lock_guard lock(m_mutex);
    Frame frame;
    if (!takeLocked(frame)) {
        return std::nullopt;
    }
    return frame;
}

bool ThreadedCapture::waitForNext(Frame& frame, int timeoutMs)
{
    std::unique_lock lock(m_mutex);
    m_changed.wait_for(lock, std::chrono::milliseconds(timeoutMs),
        [this] { return m_mailbox.has_value() || m_finished; });
    return takeLocked(frame);
}

CaptureStatus ThreadedCapture::statusLocked(Clock::time_point now) const
{
    CaptureStatus s;
    s.captured = m_captured;
    s.delivered = m_delivered;
    s.dropped = m_dropped;
    s.stalls = m_stalls;
    const auto since = std::chrono::duration_cast<std::chrono::milliseconds>(now - m_lastFrameAt);
    s.msSinceLastFrame = int(since.count());
    if (m_finished) {
        s.state = m_finalState;
        s.message = m_finalState == CaptureState::Failed
            ? m_error
            : QStringLiteral("%1: %2 after %3 frames")
                  .arg(m_description,
                      m_stopped ? QStringLiteral("stopped") : QStringLiteral("end of frames"))
                  .arg(m_captured);
    } else if (s.msSinceLastFrame > m_options.stallTimeoutMs) {
        s.state = CaptureState::Stalled;
        s.message = QStringLiteral("%1: stalled, no frame for %2 ms")
                        .arg(m_description)
                        .arg(s.msSinceLastFrame);
    } else {
        s.state = m_captured == 0 ? CaptureState::Starting : CaptureState::Running;
    }
    return s;
}

CaptureStatus ThreadedCapture::status() const
{
    const std::lock_guard lock(m_mutex);
    return statusLocked(Clock::now());
}

bool ThreadedCapture::read(Frame& frame)
{
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [this] { return m_mailbox.has_value() || m_finished; });
    return takeLocked(frame);
}

QString ThreadedCapture::errorString() const
{
    const std::lock_guard lock(m_mutex);
    return m_finished && m_finalState == CaptureState::Failed ? m_error : QString();
}

QString ThreadedCapture::description() const
{
    return m_description;
}

} // namespace tandem
