#include "livesimulation.h"

#include "detection/detector.h"
#include "sim/followrecording.h"

namespace tandem {

LiveSimulation::LiveSimulation(QObject* parent)
    : LiveRun(parent)
{ }

LiveSimulation::~LiveSimulation()
{
    stop();
}

bool LiveSimulation::start(FollowSimulationOptions options)
{
    if (isRunning()) {
        return false;
    }
    options.realTimeFactor = 1.0;
    options.stop = stopFlag();
    m_requestedLeader = -1;
    options.requestedLeader = &m_requestedLeader;
    options.beforeDetection = [this](Detector& detector) { applyPendingOptions(detector); };
    options.beforeStep = [this](FollowController& controller) {
        if (const std::optional<FollowOptions> pending = takePendingFollowOptions()) {
            controller.setOptions(*pending);
        }
    };
    {
        const std::lock_guard lock(m_mutex);
        m_options = options;
    }
    setInitialOptions(options.search, options.decision);
    return launch([this, options] {
        FollowSimulationSummary summary;
        QString error;
        const bool ok = runFollowSimulation(
            options,
            [this](const FollowSimulationRow& row) {
                record([&row](SessionRecorder& recorder, int step) {
                    return recordFollowRow(recorder, row, step);
                });
                if (row.frames.empty()) {
                    return;
                }
                const FollowSimulationFrame& f = row.frames.back();
                post(LiveFrame{f.image, f.detection, row.tick.step, row.tS, true,
                    row.trueDistanceCm, row.trueOffsetCm, row.trueYawDeg, row.estimatedYawDeg,
                    f.trueBox, {}, f.agents, f.leaderId});
            },
            &summary, &error);
        return ok ? QString() : error;
    });
}

QString LiveSimulation::description() const
{
    const std::lock_guard lock(m_mutex);
    return tr("Simulated world (%1)").arg(trajectoryName(m_options.trajectory));
}

SessionSettings LiveSimulation::recordingSettings() const
{
    FollowSimulationOptions o;
    {
        const std::lock_guard lock(m_mutex);
        o = m_options;
    }
    o.search = searchOptions();
    o.decision = decisionOptions();
    if (const std::optional<FollowOptions> follow = followOptions()) {
        o.follow = *follow; // as changed since the start
    }
    return followSessionSettings(o, QStringLiteral("tandem (simulated world)"), {});
}

} // namespace tandem
