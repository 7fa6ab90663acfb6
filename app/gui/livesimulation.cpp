#include "livesimulation.h"

#include <QMetaObject>

#include "detection/detector.h"

namespace tandem {

LiveSimulation::LiveSimulation(QObject* parent)
    : QObject(parent)
{
    qRegisterMetaType<tandem::LiveFrame>();
}

LiveSimulation::~LiveSimulation()
{
    stop();
}

bool LiveSimulation::start(FollowSimulationOptions options)
{
    if (m_thread.joinable()) {
        return false;
    }
    m_stop = false;
    options.realTimeFactor = 1.0;
    options.stop = &m_stop;
    options.beforeDetection = [this](Detector& detector) {
        std::optional<DecisionOptions> pending;
        {
            const std::lock_guard lock(m_mutex);
            pending.swap(m_pendingDecision);
        }
        if (pending) {
            detector.setDecisionOptions(*pending);
        }
    };
    m_thread = std::thread([this, options] {
        FollowSimulationSummary summary;
        QString error;
        const bool ok = runFollowSimulation(
            options,
            [this](const FollowSimulationRow& row) {
                if (row.frames.empty()) {
                    return;
                }
                const FollowSimulationFrame& f = row.frames.back();
                LiveFrame frame{f.image, f.detection, row.step, row.tS, row.trueDistanceCm,
                    row.trueOffsetCm, row.trueYawDeg, row.estimatedYawDeg, f.trueBox};
                ++m_produced;
                bool ask = false;
                {
                    const std::lock_guard lock(m_mutex);
                    if (m_detectMs.size() >= 20000) { // the last 10-20 minutes
                        m_detectMs.erase(m_detectMs.begin(), m_detectMs.begin() + 10000);
                    }
                    m_detectMs.push_back(f.detection.detectMs);
                    if (m_mailbox) {
                        ++m_dropped; // the GUI has not taken the last one: the newest wins
                    }
                    m_mailbox = std::move(frame);
                    ask = !m_deliveryPending;
                    m_deliveryPending = true;
                }
                if (ask) {
                    QMetaObject::invokeMethod(this, &LiveSimulation::deliver, Qt::QueuedConnection);
                }
            },
            &summary, &error);
        {
            const std::lock_guard lock(m_mutex);
            if (!ok) {
                m_error = error;
            }
        }
        QMetaObject::invokeMethod(this, &LiveSimulation::finished, Qt::QueuedConnection);
    });
    return true;
}

void LiveSimulation::stop()
{
    m_stop = true;
    if (m_thread.joinable()) {
        m_thread.join();
    }
}

std::vector<double> LiveSimulation::detectMs() const
{
    const std::lock_guard lock(m_mutex);
    return m_detectMs;
}

void LiveSimulation::setDecisionOptions(const DecisionOptions& options)
{
    const std::lock_guard lock(m_mutex);
    m_pendingDecision = options;
}

QString LiveSimulation::errorString() const
{
    const std::lock_guard lock(m_mutex);
    return m_error;
}

void LiveSimulation::deliver()
{
    std::optional<LiveFrame> frame;
    {
        const std::lock_guard lock(m_mutex);
        frame.swap(m_mailbox);
        m_deliveryPending = false;
    }
    if (frame) {
        Q_EMIT frameReady(*frame);
    }
}

} // namespace tandem
