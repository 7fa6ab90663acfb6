#include "followrobot.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonObject>
#include <QTimer>

#include "cliutil.h"
#include "control/followloop.h"
#include "detection/detectorfactory.h"
#include "detection/detector.h"
#include "detection/viewclass.h"
#include "followcsv.h"
#include "interruptwatch.h"
#include "robot/tcprobotlink.h"
#include "video/framesource.h"
#include "video/sessiondetector.h"
#include "video/sessionrecorder.h"
#include "video/threadedcapture.h"

namespace tandem::cli {

namespace {

/** A camera frame with what the detector made of it, waiting for the next period. */
struct DetectedFrame
{
    cv::Mat image;
    FrameDetection detection;
    std::optional<FollowMeasurement> measurement;
    double frameS = 0; ///< when it arrived, on the loop's clock
};

/** Frames detected on the detection thread, taken by the control period on the event loop. */
class DetectionMailbox
{
public:
    void put(DetectedFrame frame)
    {
        const std::lock_guard lock(m_mutex);
        // The loop takes the newest detection; a few frames wait at most (memory stays flat).
        if (m_frames.size() >= 4) {
            m_frames.erase(m_frames.begin());
        }
        m_frames.push_back(std::move(frame));
    }
    std::vector<DetectedFrame> take()
    {
        const std::lock_guard lock(m_mutex);
        return std::exchange(m_frames, {});
    }
    void fail(const QString& error)
    {
        const std::lock_guard lock(m_mutex);
        if (m_error.isEmpty()) {
            m_error = error;
        }
    }
    QString error() const
    {
        const std::lock_guard lock(m_mutex);
        return m_error;
    }

private:
    mutable std::mutex m_mutex;
    std::vector<DetectedFrame> m_frames;
    QString m_error;
};

SessionSettings robotSessionSettings(
    const FollowRobotOptions& o, const DetectorSpec& spec, double fps)
{
    SessionSettings s;
    s.source = o.camera;
    s.search = o.search;
    s.decision = o.decision;
    setSessionDetector(&s, spec);
    s.fps = fps;
    s.run = QJsonObject{{QStringLiteral("producer"), QStringLiteral("tandem-cli follow --host")},
        {QStringLiteral("host"), o.host}, {QStringLiteral("port"), int(o.port)},
        {QStringLiteral("camera"), o.camera}, {QStringLiteral("filter"), o.filter},
        {QStringLiteral("set_point_cm"), o.follow.setPointCm},
        {QStringLiteral("distance_gain"), o.follow.distanceGain},
        {QStringLiteral("bearing_gain"), o.follow.bearingGain},
        {QStringLiteral("offset_rotation_gain"), o.follow.offsetRotationGain},
        {QStringLiteral("profile"), o.profilePath}};
    return s;
}

} // namespace

int runFollowRobot(const FollowRobotOptions& o)
{
    const DetectorSpec spec = o.detector.orWifiCascades(o.cascadeDir);
    QString error;
    std::unique_ptr<Detector> detector = makeDetector(spec, o.search, o.decision, &error);
    if (!detector) {
        err() << "tandem-cli follow: " << error << "\n";
        return ExitFailure;
    }
    std::unique_ptr<FrameSource> source = openFrameSource(o.camera, &error);
    auto* capture = dynamic_cast<ThreadedCapture*>(source.get());
    if (!source || !capture) {
        err() << "tandem-cli follow: --camera: "
              << (source ? QStringLiteral("'%1' is not a stream or a camera").arg(o.camera) : error)
              << "\n";
        return ExitFailure;
    }
    FollowCsv csv;
    if (!o.csvPath.isEmpty() && !csv.open(o.csvPath, false, &error)) {
        err() << "tandem-cli follow: " << error << "\n";
        return ExitFailure;
    }
    std::unique_ptr<SessionRecorder> recorder;
    if (!o.recordDir.isEmpty()) {
        const double fps = capture->nominalFps() > 0 ? capture->nominalFps() : 15.0;
        recorder = SessionRecorder::create(o.recordDir, robotSessionSettings(o, spec, fps), &error);
        if (!recorder) {
            err() << "tandem-cli follow: --record: " << error << "\n";
            return ExitFailure;
        }
    }

    // The loop's clock, shared by the control periods, the replies and the frames.
    const auto started = std::chrono::steady_clock::now();
    const auto clockS = [started] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    };

    // Detection on a thread of its own: a full search can take longer than a period.
    DetectionMailbox mailbox;
    std::atomic<bool> stopDetecting{false};
    std::thread detecting([&, detector = std::move(detector)]() mutable {
        try {
            Frame frame;
            while (!stopDetecting.load()) {
                if (!capture->waitForNext(frame, 100)) {
                    const CaptureState state = capture->status().state;
                    if (state == CaptureState::Ended || state == CaptureState::Failed) {
                        mailbox.fail(QStringLiteral("the camera %1: %2")
                                         .arg(QLatin1String(captureStateName(state)),
                                             capture->errorString()));
                        return;
                    }
                    continue;
                }
                DetectedFrame d;
                d.frameS = clockS();
                d.image = frame.image;
                if (d.image.channels() == 1) {
                    cv::cvtColor(d.image, d.image, cv::COLOR_GRAY2BGR);
                }
                d.detection = detector->detect(d.image);
                d.measurement = measureDecision(d.image, d.detection.decision);
                mailbox.put(std::move(d));
            }
        } catch (const cv::Exception& e) {
            mailbox.fail(
                QStringLiteral("detection: OpenCV: %1").arg(QString::fromStdString(e.err)));
        } catch (const std::exception& e) {
            mailbox.fail(QStringLiteral("detection: %1").arg(QString::fromUtf8(e.what())));
        }
    });

    TcpRobotLink::Options linkOptions;
    linkOptions.host = o.host;
    linkOptions.port = o.port;
    TcpRobotLink link(linkOptions);
    FollowLoop loop(o.follow);
    const double periodS = loop.model().controlPeriodS;
    QString failure; // why the run ended early, if it did
    bool everConnected = false;
    int detections = 0;
    QString recordError;
    const auto fail = [&](const QString& why) {
        if (failure.isEmpty()) {
            failure = why;
            link.stop();
            QCoreApplication::exit(1);
        }
    };
    QObject::connect(&link, &RobotLink::replyReceived, [&](const wifibot::Reply& reply) {
        loop.addReply(reply, clockS() - std::max<qint64>(0, link.replyLagMs()) / 1000.0);
    });
    QObject::connect(&link, &RobotLink::stateChanged, [&](RobotLink::State state) {
        if (state == RobotLink::State::Connected) {
            everConnected = true;
        } else if (state == RobotLink::State::Lost) {
            fail(QStringLiteral("the link to %1:%2 was lost: %3")
                     .arg(o.host)
                     .arg(o.port)
                     .arg(link.lastError()));
        }
    });

    std::optional<FollowTick> last;
    const auto period = [&](const FollowTick& tick, std::vector<DetectedFrame>& frames) {
        if (link.state() == RobotLink::State::Connected) {
            link.setSpeeds(tick.command.left, tick.command.right);
        }
        const QString viewClass
            = tick.measurement ? viewClassName(tick.measurement->viewClass) : QString();
        csv.write(tick.tS, tick.step, viewClass,
            tick.measurement ? tick.measurement->yawDeg : std::nullopt, nullptr);
        detections += tick.measurement ? 1 : 0;
        if (recorder && recordError.isEmpty()) {
            bool ok = true;
            for (const DetectedFrame& f : frames) {
                TelemetryRow t = tick.telemetry();
                t.frameTimeS = f.frameS;
                t.detection = telemetryDetection(f.detection);
                ok = ok && recorder->addFrame(f.image, t);
            }
            ok = ok && (!frames.empty() || recorder->addRow(tick.telemetry()));
            if (!ok) {
                recordError = recorder->errorString();
            }
        }
        frames.clear();
        last = tick;
    };
    // Frames taken from the mailbox that no period has recorded yet.
    std::vector<DetectedFrame> pending;
    QTimer control;
    control.setInterval(int(periodS * 1000));
    control.setTimerType(Qt::PreciseTimer);
    QObject::connect(&control, &QTimer::timeout, [&] {
        if (const QString e = mailbox.error(); !e.isEmpty()) {
            fail(e);
            return;
        }
        const double nowS = clockS();
        const CaptureStatus camera = capture->status();
        const bool anyFrame = camera.captured > 0;
        if ((anyFrame && camera.msSinceLastFrame > o.stallMs)
            || (!anyFrame && nowS * 1000 > o.firstFrameMs)) {
            fail(QStringLiteral("the camera %1 gave no frame for %2 ms: robot stopped")
                     .arg(o.camera)
                     .arg(camera.msSinceLastFrame));
            return;
        }
        if (!everConnected && nowS * 1000 > o.firstFrameMs) {
            fail(QStringLiteral("could not connect to %1:%2: %3")
                     .arg(o.host)
                     .arg(o.port)
                     .arg(link.lastError()));
            return;
        }
        for (DetectedFrame& f : mailbox.take()) {
            if (f.measurement) {
                loop.addMeasurement(*f.measurement);
            }
            pending.push_back(std::move(f));
        }
        // The period nearest to now (the timer's jitter either way), and any it fell behind.
        loop.advanceTo(
            nowS + 0.5 * periodS, [&](const FollowTick& tick) { period(tick, pending); });
    });
    QTimer report;
    report.setInterval(1000);
    QObject::connect(&report, &QTimer::timeout, [&] {
        if (!last) {
            return;
        }
        const FollowStep& s = last->step;
        out() << QStringLiteral("t=%1 distance ekf=%2 cm offset ekf=%3 cm tracking=%4 command "
                                "left=%5 right=%6")
                     .arg(clockS(), 0, 'f', 1)
                     .arg(s.ekfDistanceCm, 0, 'f', 1)
                     .arg(s.ekfOffsetCm, 0, 'f', 1)
                     .arg(s.tracking ? 1 : 0)
                     .arg(last->command.left)
                     .arg(last->command.right)
              << (last->guarded ? QStringLiteral(" (guard: the controller's speeds refused)")
                                : QString())
              << "\n";
        out().flush();
    });
    QTimer end;
    end.setSingleShot(true);
    QObject::connect(&end, &QTimer::timeout, [] { QCoreApplication::exit(0); });
    InterruptWatch interrupts("follow");
    interrupts.onInterrupt([&](int signal) {
        out() << QStringLiteral("t=%1 interrupted by %2: stopping\n")
                     .arg(clockS(), 0, 'f', 1)
                     .arg(signal == SIGINT ? QStringLiteral("SIGINT") : QStringLiteral("SIGTERM"));
        out().flush();
        QCoreApplication::exit(0);
    });

    link.open();
    control.start();
    report.start();
    if (o.durationS > 0) {
        end.start(int(o.durationS * 1000));
    }
    QCoreApplication::exec();

    link.close(); // the stop frame, last
    stopDetecting = true;
    detecting.join(); // within a wait (100 ms) and one detection
    capture->stop();
    out() << QStringLiteral("stopped: periods=%1 detections=%2 replies=%3 crc_errors=%4\n")
                 .arg(loop.periods())
                 .arg(detections)
                 .arg(link.replies())
                 .arg(link.crcErrors());
    out().flush();
    bool ok = failure.isEmpty();
    if (!failure.isEmpty()) {
        err() << "tandem-cli follow: " << failure << "\n";
    }
    if (!csv.commit(&error)) {
        err() << "tandem-cli follow: " << error << "\n";
        ok = false;
    }
    if (recorder && (!recordError.isEmpty() || !recorder->close())) {
        err() << "tandem-cli follow: --record: "
              << (recordError.isEmpty() ? recorder->errorString() : recordError) << "\n";
        ok = false;
    }
    if (interrupts.signal() != 0) {
        return 128 + interrupts.signal();
    }
    return ok ? ExitOk : ExitFailure;
}

} // namespace tandem::cli
