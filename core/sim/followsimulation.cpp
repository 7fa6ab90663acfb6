#include "sim/followsimulation.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "control/followloop.h"
#include "detection/cascadebank.h"
#include "detection/detector.h"
#include "detection/detectorfactory.h"
#include "detection/orientation.h"
#include "estimation/orderstatistics.h"
#include "robot/wifibotprotocol.h"
#include "sim/simsession.h"
#include "sim/simworld.h"

namespace tandem {

namespace {

struct Rms
{
    double sum = 0;
    int n = 0;
    void add(double e)
    {
        sum += e * e;
        ++n;
    }
    double value() const { return n ? std::sqrt(sum / n) : 0.0; }
};

/** The three paths' errors against one truth. */
struct PathErrors
{
    Rms raw, median, ekf;
    void add(double rawValue, double medianValue, double ekfValue, double truth)
    {
        raw.add(rawValue - truth);
        median.add(medianValue - truth);
        ekf.add(ekfValue - truth);
    }
    PathRmse value() const { return {raw.value(), median.value(), ekf.value()}; }
};

} // namespace

bool runFollowSimulation(const FollowSimulationOptions& o,
    const std::function<void(const FollowSimulationRow&)>& onRow, FollowSimulationSummary* summary,
    QString* error)
{
    const std::unique_ptr<Detector> detector
        = makeDetector(o.detector.isEmpty() ? DetectorSpec::wifiCascades(o.cascadeDir) : o.detector,
            o.search, o.decision, error);
    if (!detector) {
        return false;
    }
    SimSession::Options sessionOptions;
    sessionOptions.robots.trajectory = o.trajectory;
    sessionOptions.robots.seed = o.seed;
    sessionOptions.seed = o.seed;
    sessionOptions.cameraFps = o.cameraFps;
    sessionOptions.cameraDelayMs = o.cameraDelayMs;
    SimSession session(sessionOptions);
    FollowLoop loop(o.follow);
    const PinholeCamera camera;
    const double periodS = loop.model().controlPeriodS;
    const auto periodMs = std::int64_t(std::lround(periodS * 1000));
    const double frameMs = 1000.0 / o.cameraFps;

    *summary = {};
    const auto started = std::chrono::steady_clock::now();
    loop.addReply(session.robots().reply(), 0.0);
    double nextFrameMs = 0;
    Rms truthError;
    PathErrors distance, offset, everyDistance, everyOffset;
    std::optional<double> heldDistance, heldOffset;
    int judged = 0, within10 = 0, within5 = 0;
    StreamingQuantile yawErrors(0.0, 180.0, 0.01);
    const int periods = int(std::lround(o.durationS / periodS));
    for (int k = 0; k < periods; ++k) {
        if (o.stop && o.stop->load()) {
            break;
        }
        if (o.realTimeFactor > 0) {
            std::this_thread::sleep_until(started
                + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(k * periodS / o.realTimeFactor)));
        }
        FollowSimulationRow row;
        row.tS = k * periodS;
        while (double(session.nowMs()) >= nextFrameMs) {
            nextFrameMs += frameMs;
            std::int64_t captureMs = 0;
            const SimFrame frame = session.cameraFrame(&captureMs);
            if (o.beforeDetection) {
                o.beforeDetection(*detector);
            }
            const FrameDetection detection
                = o.idealDetections ? FrameDetection{} : detector->detect(frame.image);
            std::optional<cv::Rect> trueBox;
            if (frame.leaderInScene && frame.truth.visible) {
                trueBox = frame.truth.windowBox;
            }
            row.frames.push_back({frame.image, captureMs, detection, trueBox});
            const Decision& d = detection.decision;
            if (o.idealDetections) {
                // The window the leader's true distance and offset give, at capture time:
                // what the loop does with perfect detections (still delayed, at the frame rate).
                const double w = o.follow.calibration.profile.widthPx(frame.geometry.distanceCm);
                FollowMeasurement measurement;
                measurement.widthPx = w;
                measurement.offsetPx
                    = frame.geometry.offsetCm * w / o.follow.calibration.robotWidthCm;
                if (o.follow.calibration.row.valid()) {
                    measurement.centreRowPx
                        = o.follow.calibration.row.rowPx(frame.geometry.distanceCm);
                }
                loop.addMeasurement(measurement);
                row.viewClass = viewClassName(frame.geometry.viewClass);
                row.capturedDistanceCm = frame.geometry.distanceCm;
                row.capturedOffsetCm = frame.geometry.offsetCm;
            } else if (auto m = measureDecision(frame.image, d)) {
                loop.addMeasurement(*m);
                row.viewClass = viewClassName(d.viewClass);
                row.capturedDistanceCm = frame.geometry.distanceCm;
                row.capturedOffsetCm = frame.geometry.offsetCm;
                // The yaw the picture shows, against the truth when it was taken.
                if (m->yawDeg) {
                    row.estimatedYawDeg = m->yawDeg;
                    row.capturedYawDeg = frame.geometry.yawDeg;
                }
            }
        }
        // The simulated robot answers at once: its state is as old as the clock says.
        loop.addReply(session.robots().reply(), session.nowMs() / 1000.0);
        if (o.beforeStep) {
            o.beforeStep(loop.controller());
        }
        row.tick = loop.step();
        session.robots().command(row.tick.command, session.nowMs());

        const LeaderGeometry g = leaderGeometry(
            camera, session.robots().followerPose(), session.robots().leaderPose());
        row.trueDistanceCm = g.distanceCm;
        row.trueOffsetCm = g.offsetCm;
        row.trueYawDeg = g.yawDeg;
        if (onRow) {
            onRow(row);
        }
        if (row.tick.step.rawDistanceCm) {
            heldDistance = row.tick.step.rawDistanceCm;
            heldOffset = row.tick.step.rawOffsetCm;
        }
        if (row.tS >= o.judgedAfterS) {
            ++judged;
            const double e = g.distanceCm - o.follow.setPointCm;
            truthError.add(e);
            within10 += std::fabs(e) <= 10.0;
            within5 += std::fabs(e) <= 5.0;
            if (row.estimatedYawDeg) {
                yawErrors.add(angleDifferenceDeg(*row.estimatedYawDeg, row.capturedYawDeg));
            }
            const FollowStep& f = row.tick.step;
            if (f.rawDistanceCm) {
                ++summary->detections;
                distance.add(*f.rawDistanceCm, f.medianDistanceCm, f.ekfDistanceCm, g.distanceCm);
                offset.add(*f.rawOffsetCm, f.medianOffsetCm, f.ekfOffsetCm, g.offsetCm);
            }
            if (heldDistance) {
                everyDistance.add(*heldDistance, f.medianDistanceCm, f.ekfDistanceCm, g.distanceCm);
                everyOffset.add(*heldOffset, f.medianOffsetCm, f.ekfOffsetCm, g.offsetCm);
            }
        }
        session.advance(periodMs);
    }
    // The end of the run: the follower is left standing.
    session.robots().command(wifibot::Command{}, session.nowMs());

    summary->periods = judged;
    summary->within10Percent = judged ? 100.0 * within10 / judged : 0.0;
    summary->within5Percent = judged ? 100.0 * within5 / judged : 0.0;
    summary->trueDistanceRmsErrorCm = truthError.value();
    summary->distance = distance.value();
    summary->offset = offset.value();
    summary->everyPeriodDistance = everyDistance.value();
    summary->everyPeriodOffset = everyOffset.value();
    summary->yawEstimates = int(yawErrors.count());
    summary->medianYawErrorDeg = yawErrors.quantile(0.5);
    summary->seconds
        = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return true;
}

} // namespace tandem
