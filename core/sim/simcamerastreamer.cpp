#include "sim/simcamerastreamer.h"

#include <opencv2/imgcodecs.hpp>

#include <QPointer>
#include <QTimer>

namespace tandem {

SimCameraStreamer::SimCameraStreamer(const SimRobots& robots, std::uint32_t seed, QObject* parent)
    : QObject(parent)
    , m_robots(robots)
    , m_world(seed)
    , m_timer(new QTimer(this))
{
    m_timer->setTimerType(Qt::PreciseTimer);
    setFrameRate(15.0);
    connect(m_timer, &QTimer::timeout, this, &SimCameraStreamer::capture);
}

SimCameraStreamer::~SimCameraStreamer()
{
    stop();
}

void SimCameraStreamer::setFrameRate(double fps)
{
    m_timer->setInterval(int(1000.0 / fps + 0.5));
}

void SimCameraStreamer::setDelayMs(int delayMs)
{
    m_delayMs = delayMs;
}

void SimCameraStreamer::setJpegQuality(int quality)
{
    m_quality = quality;
}

void SimCameraStreamer::start()
{
    m_timer->start();
}

void SimCameraStreamer::stop()
{
    m_timer->stop();
    if (m_render.valid()) {
        m_render.wait();
    }
}

void SimCameraStreamer::capture()
{
    if (m_busy.load()) {
        ++m_skipped;
        return;
    }
    m_busy = true;
    const Pose2D follower = m_robots.followerPose();
    const std::vector<Pose2D> robots = m_robots.robotPoses();
    const qint64 captureMs = m_robots.nowMs();
    const int index = m_frameIndex++;
    QPointer<SimCameraStreamer> self(this);
    // The render runs on its own thread; the frame comes back through the event loop and
    // leaves after the pipeline delay, counted from its capture.
    m_render = std::async(std::launch::async, [this, self, follower, robots, captureMs, index] {
        const SimFrame frame = m_world.renderRobots(follower, robots, index);
        std::vector<uchar> bytes;
        cv::imencode(".jpg", frame.image, bytes, {cv::IMWRITE_JPEG_QUALITY, m_quality});
        const QByteArray jpeg(reinterpret_cast<const char*>(bytes.data()), qsizetype(bytes.size()));
        m_busy = false;
        QMetaObject::invokeMethod(
            this,
            [self, jpeg, captureMs] {
                if (!self) {
                    return;
                }
                const qint64 wait
                    = std::max<qint64>(0, captureMs + self->m_delayMs - self->m_robots.nowMs());
                QTimer::singleShot(int(wait), self, [self, jpeg, captureMs] {
                    if (self) {
                        ++self->m_rendered;
                        Q_EMIT self->frameReady(jpeg, captureMs);
                    }
                });
            },
            Qt::QueuedConnection);
    });
}

} // namespace tandem
