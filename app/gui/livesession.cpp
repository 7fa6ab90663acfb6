#include "livesession.h"

#include <algorithm>

#include <QDateTime>
#include <QMessageBox>
#include <QWidget>

#include "estimation/orderstatistics.h"
#include "followpanel.h"
#include "liverun.h"
#include "livesimulation.h"

namespace tandem {

LiveSession::LiveSession(FollowPanel* followPanel, QWidget* window)
    : QObject(window)
    , m_followPanel(followPanel)
    , m_window(window)
{ }

bool LiveSession::isLive() const
{
    return m_run && m_run->isRunning();
}

bool LiveSession::hasRunsEnding() const
{
    const QList<LiveRun*> runs = findChildren<LiveRun*>();
    return std::any_of(runs.begin(), runs.end(), [](const LiveRun* r) { return !r->hasEnded(); });
}

void LiveSession::start(LiveRun* run)
{
    stop();
    run->setParent(this);
    m_guiMs.clear();
    m_framesShown = 0;
    m_run = run;
    connect(run, &LiveRun::frameReady, this, &LiveSession::frameReady);
    connect(run, &LiveRun::notice, this, &LiveSession::statusMessage);
    connect(run, &LiveRun::finished, this, [this, run] {
        if (run != m_run) {
            return;
        }
        Q_EMIT ended();
        const QString why = run->errorString();
        if (why.isEmpty()) {
            Q_EMIT statusMessage(tr("%1 ended").arg(run->description()));
        } else {
            Q_EMIT statusMessage(tr("%1 stopped: %2").arg(run->description(), why));
            // Not modal: the window goes on (and a test or a long run is not held up).
            auto* box = new QMessageBox(QMessageBox::Warning, tr("Live"),
                tr("%1 stopped:\n%2").arg(run->description(), why), QMessageBox::Ok, m_window);
            box->setAttribute(Qt::WA_DeleteOnClose);
            box->open();
        }
    });
    m_startedMs = QDateTime::currentMSecsSinceEpoch();
}

void LiveSession::stop()
{
    if (!m_run) {
        return;
    }
    // Never waits for the run's thread: it ends on its own and the run goes when it has.
    LiveRun* run = m_run;
    m_run = nullptr;
    run->requestStop();
    // A frame it queued before stopping must not reach the window any more.
    disconnect(run, nullptr, this, nullptr);
    if (run->hasEnded()) {
        run->deleteLater();
    } else {
        connect(run, &LiveRun::finished, run, &QObject::deleteLater);
    }
}

void LiveSession::abandonEnding()
{
    // A run whose thread is still held by its source (a stalled stream) is let go rather than
    // waited for: closing the window never waits on a source.
    for (LiveRun* run : findChildren<LiveRun*>()) {
        if (!run->hasEnded()) {
            run->abandon();
        }
    }
}

void LiveSession::requestLeader(int id)
{
    if (auto* simulation = qobject_cast<LiveSimulation*>(m_run)) {
        simulation->requestLeader(id);
    }
}

void LiveSession::setSimulationOptions(const FollowSimulationOptions& options)
{
    m_simulationOptions = options;
    // The calibration and tuning come with the world; set point, gains and filter are the
    // user's (saved).
    m_followPanel->setOptions(m_followPanel->applyTo(options.follow));
}

void LiveSession::setSourceCalibration(const DistanceCalibration& calibration)
{
    m_sourceCalibration = calibration;
}

FollowOptions LiveSession::sourceFollowOptions() const
{
    FollowOptions o = m_followPanel->applyTo(m_simulationOptions.follow);
    if (m_sourceCalibration) {
        o.calibration = *m_sourceCalibration;
    }
    return o;
}

void LiveSession::applyFollow()
{
    m_simulationOptions.follow = m_followPanel->applyTo(m_simulationOptions.follow);
    // From the next control period: the simulation's with its world's profile, a source's with
    // the camera's.
    if (qobject_cast<LiveSimulation*>(m_run)) {
        m_run->setFollowOptions(m_simulationOptions.follow);
    } else if (m_run) {
        m_run->setFollowOptions(sourceFollowOptions());
    }
}

void LiveSession::setDecisionOptions(const DecisionOptions& options)
{
    if (m_run) {
        m_run->setDecisionOptions(options); // from the next frame
    }
}

void LiveSession::setSearchOptions(const SearchOptions& options)
{
    if (m_run) {
        m_run->setSearchOptions(options); // from the next frame
    }
}

void LiveSession::countFrame(double guiMs)
{
    ++m_framesShown;
    if (m_guiMs.size() >= 20000) {
        m_guiMs.erase(m_guiMs.begin(), m_guiMs.begin() + 10000); // the last 10-20 minutes
    }
    m_guiMs.push_back(guiMs);
}

LiveStats LiveSession::stats() const
{
    LiveStats s;
    s.frames = m_framesShown;
    if (m_run) {
        s.dropped = m_run->dropped();
        s.detectMsP50 = quantile(m_run->detectMs(), 0.5);
    }
    s.guiMsP95 = quantile(m_guiMs, 0.95);
    return s;
}

QString LiveSession::statusLine(const LiveFrame& frame) const
{
    const FollowStep& f = frame.step;
    const auto cm = [](const std::optional<double>& v) {
        return v ? QString::number(*v, 'f', 0) : QStringLiteral("-");
    };
    const auto truth = [&frame](double v) {
        return frame.hasTruth ? QString::number(v, 'f', 0) : QStringLiteral("-");
    };
    const double seconds
        = std::max(1e-3, (QDateTime::currentMSecsSinceEpoch() - m_startedMs) / 1000.0);
    return tr("t %1 s | distance true %2, raw %3, EKF %4 cm | offset true %5, EKF %6 cm | yaw true "
              "%7°, seen %8° | %9 fps, detection %10 ms, %11 dropped%12")
        .arg(frame.tS, 0, 'f', 1)
        .arg(truth(frame.trueDistanceCm))
        .arg(cm(f.rawDistanceCm))
        .arg(f.ekfDistanceCm, 0, 'f', 0)
        .arg(truth(frame.trueOffsetCm))
        .arg(f.ekfOffsetCm, 0, 'f', 0)
        .arg(truth(frame.trueYawDeg))
        .arg(cm(frame.estimatedYawDeg))
        .arg(m_framesShown / seconds, 0, 'f', 1)
        .arg(frame.detection.detectMs, 0, 'f', 1)
        .arg(m_run ? m_run->dropped() : 0)
        .arg(m_run && m_run->isRecording() ? tr(" | recording") : QString());
}

} // namespace tandem
