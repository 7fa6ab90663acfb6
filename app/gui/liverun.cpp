#include "liverun.h"

#include <QMetaObject>

#include "detection/detector.h"
#include "video/sessionrecorder.h"
#include "workerguard.h"

namespace tandem {

LiveRun::LiveRun(QObject* parent)
    : QObject(parent)
{
    qRegisterMetaType<tandem::LiveFrame>();
}

LiveRun::~LiveRun()
{
    // Subclasses stop in their own destructors, before their members go; this is a backstop.
    stop();
}

bool LiveRun::launch(std::function<QString()> body)
{
    if (m_thread.joinable()) {
        return false;
    }
    m_stop = false;
    m_ended = false;
    m_thread = std::thread([this, body = std::move(body)] {
        QString error;
        const QString thrown = runGuarded(description(), [&body, &error] { error = body(); });
        if (!thrown.isEmpty()) {
            error = thrown;
        }
        {
            const std::lock_guard lock(m_mutex);
            m_error = error;
        }
        m_ended = true;
        QMetaObject::invokeMethod(this, &LiveRun::finished, Qt::QueuedConnection);
    });
    return true;
}

void LiveRun::stop()
{
    m_stop = true;
    if (m_thread.joinable()) {
        m_thread.join();
    }
    stopRecording(nullptr);
}

void LiveRun::requestStop()
{
    m_stop = true;
    stopRecording(nullptr);
}

void LiveRun::abandon()
{
    m_stop = true;
    stopRecording(nullptr);
    setParent(nullptr);
    if (m_thread.joinable()) {
        m_thread.detach();
    }
}

bool LiveRun::startRecording(const QString& dir, QString* error)
{
    const SessionSettings settings = recordingSettings();
    const std::lock_guard lock(m_recordingMutex);
    if (m_recording) {
        *error = tr("%1: a recording is running already").arg(dir);
        return false;
    }
    if (!isRunning()) {
        *error = tr("%1: the run has ended, nothing to record").arg(dir);
        return false;
    }
    m_recording = SessionRecorder::create(dir, settings, error);
    m_recordingError.clear();
    m_recordedSteps = 0;
    m_recordingArmed = true;
    m_recordedOptions = {settings.search, settings.decision};
    m_recordingOn = m_recording != nullptr;
    return m_recordingOn;
}

bool LiveRun::stopRecording(QString* error)
{
    const std::lock_guard lock(m_recordingMutex);
    if (!m_recording) {
        return true;
    }
    const bool ok = m_recordingError.isEmpty() && m_recording->close();
    if (!ok && error) {
        *error = m_recordingError.isEmpty() ? m_recording->errorString() : m_recordingError;
    }
    m_recording.reset();
    m_recordingOn = false;
    return ok;
}

bool LiveRun::isRecording() const
{
    return m_recordingOn.load();
}

void LiveRun::record(const std::function<bool(SessionRecorder&, int step)>& write)
{
    const std::lock_guard lock(m_recordingMutex);
    if (m_recording && !m_recordingArmed && m_recordingError.isEmpty()
        && !write(*m_recording, m_recordedSteps++)) {
        m_recordingError = m_recording->errorString();
    }
}

void LiveRun::post(LiveFrame frame)
{
    if (m_stop.load()) {
        return; // stopped: the window has let go of this run
    }
    ++m_produced;
    bool ask = false;
    {
        const std::lock_guard lock(m_mutex);
        if (m_detectMs.size() >= 20000) { // the last 10-20 minutes
            m_detectMs.erase(m_detectMs.begin(), m_detectMs.begin() + 10000);
        }
        m_detectMs.push_back(frame.detection.detectMs);
        if (m_mailbox) {
            ++m_dropped; // the GUI has not taken the last one: the newest wins
        }
        m_mailbox = std::move(frame);
        ask = !m_deliveryPending;
        m_deliveryPending = true;
    }
    if (ask) {
        QMetaObject::invokeMethod(this, &LiveRun::deliver, Qt::QueuedConnection);
    }
}

void LiveRun::setFollowOptions(const FollowOptions& options)
{
    const std::lock_guard lock(m_mutex);
    m_pendingFollow = options;
    m_follow = options;
}

std::optional<FollowOptions> LiveRun::takePendingFollowOptions()
{
    const std::lock_guard lock(m_mutex);
    return std::exchange(m_pendingFollow, std::nullopt);
}

std::optional<FollowOptions> LiveRun::followOptions() const
{
    const std::lock_guard lock(m_mutex);
    return m_follow;
}

void LiveRun::setInitialOptions(const SearchOptions& search, const DecisionOptions& decision)
{
    const std::lock_guard lock(m_mutex);
    m_search = search;
    m_decision = decision;
    m_pendingSearch.reset();
    m_pendingDecision.reset();
}

void LiveRun::applyPendingOptions(Detector& detector)
{
    std::optional<DecisionOptions> decision;
    std::optional<SearchOptions> search;
    {
        const std::lock_guard lock(m_mutex);
        decision.swap(m_pendingDecision);
        search.swap(m_pendingSearch);
    }
    if (decision) {
        detector.setDecisionOptions(*decision);
    }
    if (search) {
        detector.setSearchOptions(*search);
    }
    const std::lock_guard lock(m_recordingMutex);
    if (!m_recording) {
        return;
    }
    if (m_recordingArmed) {
        // The recording's first frame: the detector as a replay starts it.
        detector.reset();
        m_recordingArmed = false;
    }
    const DetectionOptions inForce{detector.searchOptions(), detector.decisionOptions()};
    if (inForce != m_recordedOptions) {
        m_recording->noteSettingsChange(inForce);
        m_recordedOptions = inForce;
    }
}

void LiveRun::postNotice(const QString& message)
{
    QMetaObject::invokeMethod(
        this, [this, message] { Q_EMIT notice(message); }, Qt::QueuedConnection);
}

std::vector<double> LiveRun::detectMs() const
{
    const std::lock_guard lock(m_mutex);
    return m_detectMs;
}

void LiveRun::setDecisionOptions(const DecisionOptions& options)
{
    const std::lock_guard lock(m_mutex);
    m_pendingDecision = options;
    m_decision = options;
}

void LiveRun::setSearchOptions(const SearchOptions& options)
{
    const std::lock_guard lock(m_mutex);
    m_pendingSearch = options;
    m_search = options;
}

DecisionOptions LiveRun::decisionOptions() const
{
    const std::lock_guard lock(m_mutex);
    return m_decision;
}

SearchOptions LiveRun::searchOptions() const
{
    const std::lock_guard lock(m_mutex);
    return m_search;
}

QString LiveRun::errorString() const
{
    const std::lock_guard lock(m_mutex);
    return m_error;
}

void LiveRun::deliver()
{
    std::optional<LiveFrame> frame;
    {
        const std::lock_guard lock(m_mutex);
        frame.swap(m_mailbox);
        m_deliveryPending = false;
    }
    // A frame queued before the run was stopped or let go reaches no one any more.
    if (frame && !m_stop.load()) {
        Q_EMIT frameReady(*frame);
    }
}

} // namespace tandem
