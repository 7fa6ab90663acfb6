#include "livesource.h"

#include <chrono>
#include <cmath>
#include <thread>

#include <opencv2/imgproc.hpp>

#include <QElapsedTimer>

#include "detection/detectorfactory.h"
#include "detection/detector.h"
#include "video/framesource.h"
#include "video/replaysource.h"
#include "video/sessiondetector.h"
#include "video/sessionrecorder.h"
#include "video/threadedcapture.h"

namespace tandem {

LiveSource::LiveSource(QObject* parent)
    : LiveRun(parent)
{ }

LiveSource::~LiveSource()
{
    stop();
}

bool LiveSource::start(LiveSourceOptions options)
{
    if (isRunning()) {
        return false;
    }
    {
        const std::lock_guard lock(m_mutex);
        m_options = options;
    }
    setInitialOptions(options.search, options.decision);
    return launch([this, options] { return run(options); });
}

QString LiveSource::run(const LiveSourceOptions& o)
{
    QString error;
    const std::unique_ptr<FrameSource> source = openFrameSource(o.input, &error);
    if (!source) {
        return error;
    }
    auto* const capture = dynamic_cast<ThreadedCapture*>(source.get());
    const bool live = capture != nullptr;
    const auto* replay = dynamic_cast<ReplaySource*>(source.get());
    // A recording replays through the cascades and settings it was recorded with, as
    // `tandem-cli replay` does; other sources through the window's.
    std::unique_ptr<Detector> detector;
    if (replay) {
        QStringList warnings;
        detector = sessionDetector(replay->settings(), {}, &warnings, &error);
        if (!detector) {
            return error;
        }
        for (const QString& warning : warnings) {
            postNotice(warning);
        }
        setInitialOptions(detector->searchOptions(), detector->decisionOptions());
        const std::lock_guard lock(m_mutex);
        // What a re-recording names: the recorded cascades or BoW model.
        m_options.detector = replay->settings().bowModel.isEmpty()
            ? DetectorSpec::ofCascades(replay->settings().cascadeFiles)
            : DetectorSpec{{}, {}, replay->settings().bowModel, {}};
    } else {
        detector = makeDetector(o.detector, o.search, o.decision, &error);
        if (!detector) {
            return error;
        }
    }
    FollowLoop loop(o.follow);
    const double periodS = loop.model().controlPeriodS;
    const double nominalFps = source->nominalFps();
    m_fps = nominalFps > 0 ? nominalFps : live ? 0.0 : std::max(0.1, o.stillsPerSecond);
    double firstLiveS = -1;
    // The last period stepped; and a frame no period has taken yet (the period it fell in had
    // a frame already), recorded with the next one.
    FollowTick last;
    std::optional<LiveFrame> untaken;
    const auto period = [&](const FollowTick& tick) {
        sendTick(tick);
        if (untaken) {
            recordFrame(*untaken, tick);
            untaken.reset();
        } else {
            recordPeriod(tick);
        }
        last = tick;
    };
    // The loop's clock starts with the frames, not with opening the source (a stream may take
    // seconds to connect); a file's time stamps count from its first frame.
    m_startedAt = Clock::now().time_since_epoch().count();
    std::optional<double> firstStampS;
    QElapsedTimer clock;
    clock.start();
    Frame frame;
    for (int index = 0; !stopRequested();) {
        // The loop's clock: a live source's wall time, a file's own time stamps (a video's, or
        // stills a few a second).
        double nowS = 0;
        if (live) {
            // Wait for a frame no longer than until the next period is due.
            const double untilNextMs = (loop.nextStepS() - clockS()) * 1000.0;
            const bool got = capture->waitForNext(frame, std::max(1, int(std::ceil(untilNextMs))));
            const CaptureStatus status = capture->status();
            {
                const std::lock_guard lock(m_mutex);
                m_captureStatus = status;
            }
            nowS = clockS();
            feed(loop);
            loop.advanceTo(nowS, period);
            if (!got) {
                if (status.state == CaptureState::Ended || status.state == CaptureState::Failed) {
                    return capture->errorString();
                }
                continue; // a period without a frame, or a stall
            }
        } else {
            if (!source->read(frame)) {
                if (untaken) {
                    recordFrame(*untaken, last); // the end: nothing shown goes unrecorded
                }
                return source->errorString();
            }
            if (!firstStampS) {
                firstStampS = std::max(0.0, frame.timestampS); // a recording's may start at 300 s
            }
            nowS = frame.timestampS > 0 ? frame.timestampS - *firstStampS
                                        : index / std::max(0.1, o.stillsPerSecond);
            // Shown at the file's own pace.
            while (!stopRequested() && clock.elapsed() < nowS * 1000.0) {
                const double leftMs = nowS * 1000.0 - double(clock.elapsed());
                std::this_thread::sleep_for(
                    std::chrono::milliseconds(int(std::min(50.0, leftMs)) + 1));
            }
            if (stopRequested()) {
                break;
            }
            feed(loop);
            loop.advanceTo(nowS, period);
        }
        cv::Mat image = frame.image;
        if (image.channels() == 1) {
            cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
        }
        if (untaken) {
            // A frame no period took before this one came: superseded, it goes on record with
            // the last period (before this frame's settings change or a recording's start).
            recordFrame(*untaken, last);
            untaken.reset();
        }
        if (replay) {
            applySettingsChange(*detector, *replay->row());
        }
        applyPendingOptions(*detector);
        LiveFrame out;
        out.detection = detector->detect(image);
        out.tS = nowS;
        if (live && nominalFps <= 0) {
            // A stream states no rate: the one it has kept since its first frame.
            if (firstLiveS < 0) {
                firstLiveS = nowS;
            } else if (nowS > firstLiveS) {
                m_fps = index / (nowS - firstLiveS);
            }
        }
        out.measurement = measureDecision(image, out.detection.decision);
        if (out.measurement) {
            out.estimatedYawDeg = out.measurement->yawDeg;
            loop.addMeasurement(*out.measurement);
        }
        // The period the frame falls in takes its detection: step it now, on a live source up
        // to one period before its time (the loop never runs further ahead of the clock).
        std::optional<FollowTick> taken;
        loop.advanceTo(nowS + periodS, [&](const FollowTick& tick) {
            sendTick(tick);
            taken = tick;
            last = tick;
        });
        out.step = taken ? taken->step : last.step;
        if (replay && replay->row() && replay->row()->trueDistanceCm) {
            out.hasTruth = true;
            out.trueDistanceCm = *replay->row()->trueDistanceCm;
            out.trueOffsetCm = replay->row()->trueOffsetCm.value_or(0.0);
        }
        out.image = image;
        if (taken) {
            recordFrame(out, *taken);
        } else {
            untaken = out; // its period had taken an earlier frame: the next one takes it
        }
        post(std::move(out));
        ++index;
    }
    return {};
}

double LiveSource::clockS() const
{
    const Clock::time_point started{Clock::duration(m_startedAt.load())};
    return std::chrono::duration<double>(Clock::now() - started).count();
}

void LiveSource::addReply(const wifibot::Reply& reply, qint64 ageMs)
{
    const double measuredS = clockS() - std::max<qint64>(0, ageMs) / 1000.0;
    const std::lock_guard lock(m_mutex);
    m_replies.emplace_back(reply, measuredS);
}

void LiveSource::setTickSink(std::function<void(const FollowTick&)> sink)
{
    const std::lock_guard lock(m_sinkMutex);
    m_tickSink = std::move(sink);
}

std::optional<CaptureStatus> LiveSource::captureStatus() const
{
    const std::lock_guard lock(m_mutex);
    return m_captureStatus;
}

void LiveSource::feed(FollowLoop& loop)
{
    if (const std::optional<FollowOptions> follow = takePendingFollowOptions()) {
        loop.setOptions(*follow);
    }
    std::vector<std::pair<wifibot::Reply, double>> replies;
    {
        const std::lock_guard lock(m_mutex);
        replies.swap(m_replies);
    }
    for (const auto& [reply, measuredS] : replies) {
        loop.addReply(reply, measuredS);
    }
}

void LiveSource::sendTick(const FollowTick& tick)
{
    const std::lock_guard lock(m_sinkMutex);
    if (m_tickSink) {
        m_tickSink(tick);
    }
}

void LiveSource::recordPeriod(const FollowTick& tick)
{
    record([&tick](SessionRecorder& recorder, int) { return recorder.addRow(tick.telemetry()); });
}

void LiveSource::recordFrame(const LiveFrame& frame, const FollowTick& tick)
{
    record([&frame, &tick](SessionRecorder& recorder, int) {
        TelemetryRow t = tick.telemetry();
        t.frameTimeS = frame.tS;
        t.detection = telemetryDetection(frame.detection);
        if (frame.hasTruth) {
            t.trueDistanceCm = frame.trueDistanceCm;
            t.trueOffsetCm = frame.trueOffsetCm;
        }
        return recorder.addFrame(frame.image, t);
    });
}

QString LiveSource::description() const
{
    const std::lock_guard lock(m_mutex);
    return m_options.input;
}

SessionSettings LiveSource::recordingSettings() const
{
    const std::lock_guard lock(m_mutex);
    SessionSettings s;
    s.source = m_options.input;
    s.search = searchOptions();
    s.decision = decisionOptions();
    setSessionDetector(&s, m_options.detector);
    if (m_fps.load() > 0) {
        s.fps = m_fps.load();
    }
    return s;
}

} // namespace tandem
