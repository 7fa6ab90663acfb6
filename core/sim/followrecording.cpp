#include "sim/followrecording.h"

#include <QFileInfo>

#include "detection/viewclass.h"
#include "video/sessiondetector.h"
#include "video/sessionrecorder.h"

namespace tandem {

SessionSettings followSessionSettings(
    const FollowSimulationOptions& o, const QString& source, const QJsonObject& extra)
{
    SessionSettings s;
    s.source = source;
    s.search = o.search;
    s.decision = o.decision;
    setSessionDetector(&s, o.detector.orWifiCascades(o.cascadeDir));
    s.fps = o.cameraFps;
    s.run = QJsonObject{{QStringLiteral("trajectory"), trajectoryName(o.trajectory)},
        {QStringLiteral("duration_s"), o.durationS}, {QStringLiteral("seed"), double(o.seed)},
        {QStringLiteral("set_point_cm"), o.follow.setPointCm},
        {QStringLiteral("filter"), measurementPathName(o.follow.path)},
        {QStringLiteral("camera_delay_ms"), o.cameraDelayMs},
        {QStringLiteral("distance_gain"), o.follow.distanceGain},
        {QStringLiteral("bearing_gain"), o.follow.bearingGain},
        {QStringLiteral("feed_forward"), o.follow.feedForward},
        {QStringLiteral("ekf_r"), o.follow.tuning.r},
        {QStringLiteral("ekf_q_position"), o.follow.tuning.q(0, 0)},
        {QStringLiteral("ekf_q_velocity"), o.follow.tuning.q(1, 1)},
        {QStringLiteral("ekf_gate_sigma"), o.follow.tuning.gateSigma},
        {QStringLiteral("ekf_delay_steps"), o.follow.tuning.delaySteps},
        {QStringLiteral("offset_ekf_r"), o.follow.offsetTuning.r},
        {QStringLiteral("offset_ekf_q_position"), o.follow.offsetTuning.q(0, 0)},
        {QStringLiteral("offset_ekf_q_velocity"), o.follow.offsetTuning.q(1, 1)},
        {QStringLiteral("use_row"), o.follow.useRow && o.follow.calibration.row.valid()},
        {QStringLiteral("row_r"), o.follow.rowVariancePx2},
        {QStringLiteral("max_range_ratio"), o.follow.maxRangeRatio},
        {QStringLiteral("use_heading"), o.follow.useHeading},
        {QStringLiteral("heading_r"), o.follow.headingVelocityVariance},
        {QStringLiteral("leader_speed_time_s"), o.follow.leaderSpeedTimeS}};
    for (auto it = extra.begin(); it != extra.end(); ++it) {
        s.run.insert(it.key(), it.value());
    }
    return s;
}

TelemetryRow followTelemetry(const FollowSimulationRow& r, int step)
{
    TelemetryRow t = r.tick.telemetry();
    t.tS = r.tS;
    t.step = step;
    t.trueDistanceCm = r.trueDistanceCm;
    t.trueOffsetCm = r.trueOffsetCm;
    return t;
}

bool recordFollowRow(SessionRecorder& recorder, const FollowSimulationRow& r, int step)
{
    TelemetryRow t = followTelemetry(r, step);
    for (const FollowSimulationFrame& frame : r.frames) {
        t.frameTimeS = frame.captureMs / 1000.0;
        t.detection = telemetryDetection(frame.detection);
        if (!recorder.addFrame(frame.image, t)) {
            return false;
        }
    }
    return !r.frames.empty() || recorder.addRow(t);
}

} // namespace tandem
