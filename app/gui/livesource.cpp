#include "livesource.h"

#include <chrono>
#include <thread>

#include <opencv2/imgproc.hpp>

#include <QElapsedTimer>

#include "detection/cascadebank.h"
#include "detection/detector.h"
#include "video/framesource.h"
#include "video/replaysource.h"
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
    CascadeBank bank;
    bank.load(o.cascadeFiles);
    if (bank.size() == 0) {
        return bank.errorString().isEmpty() ? tr("no cascades") : bank.errorString();
    }
    Detector detector(std::move(bank), o.search, o.decision);
    FollowController controller(o.follow);
    const bool live = dynamic_cast<ThreadedCapture*>(source.get()) != nullptr;
    const auto* replay = dynamic_cast<ReplaySource*>(source.get());
    const double nominalFps = source->nominalFps();
    m_fps = nominalFps > 0 ? nominalFps : live ? 0.0 : std::max(0.1, o.stillsPerSecond);
    double firstLiveS = -1;
    QElapsedTimer clock;
    clock.start();
    Frame frame;
    for (int index = 0; !stopRequested(); ++index) {
        if (!source->read(frame)) {
            return source->errorString();
        }
        // Files are shown at their own pace: a video's time stamps, stills a few a second.
        const double dueS = live   ? clock.elapsed() / 1000.0
            : frame.timestampS > 0 ? frame.timestampS
                                   : index / std::max(0.1, o.stillsPerSecond);
        while (!live && !stopRequested() && clock.elapsed() < dueS * 1000.0) {
            const double leftMs = dueS * 1000.0 - double(clock.elapsed());
            std::this_thread::sleep_for(std::chrono::milliseconds(int(std::min(50.0, leftMs)) + 1));
        }
        if (stopRequested()) {
            break;
        }
        cv::Mat image = frame.image;
        if (image.channels() == 1) {
            cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
        }
        applyPendingOptions(detector);
        LiveFrame out;
        out.detection = detector.detect(image);
        out.tS = live || frame.timestampS <= 0 ? dueS : frame.timestampS;
        if (live && nominalFps <= 0) {
            // A stream states no rate: the one it has kept since its first frame.
            if (firstLiveS < 0) {
                firstLiveS = dueS;
            } else if (dueS > firstLiveS) {
                m_fps = index / (dueS - firstLiveS);
            }
        }
        out.measurement = measureDecision(image, out.detection.decision);
        if (out.measurement) {
            out.estimatedYawDeg = out.measurement->yawDeg;
        }
        out.step = controller.step(0.0, 0.0, out.measurement);
        if (replay && replay->row() && replay->row()->trueDistanceCm) {
            out.hasTruth = true;
            out.trueDistanceCm = *replay->row()->trueDistanceCm;
            out.trueOffsetCm = replay->row()->trueOffsetCm.value_or(0.0);
        }
        out.image = image;
        recordFrame(out);
        post(std::move(out));
    }
    return {};
}

void LiveSource::recordFrame(const LiveFrame& frame)
{
    record([&frame](SessionRecorder& recorder, int step) {
        TelemetryRow t;
        t.tS = frame.tS;
        t.step = step;
        t.frameTimeS = frame.tS;
        t.detection = telemetryDetection(frame.detection);
        t.rawDistanceCm = frame.step.rawDistanceCm;
        t.rawOffsetCm = frame.step.rawOffsetCm;
        t.ekfDistanceCm = frame.step.ekfDistanceCm;
        t.ekfOffsetCm = frame.step.ekfOffsetCm;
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
    for (const QString& path : m_options.cascadeFiles) {
        s.cascadeFiles << path;
        s.cascadeSha256 << fileSha256(path);
    }
    s.search = searchOptions();
    s.decision = decisionOptions();
    if (m_fps.load() > 0) {
        s.fps = m_fps.load();
    }
    return s;
}

} // namespace tandem
