#pragma once

#include <atomic>
#include <cstdint>
#include <future>

#include <QByteArray>
#include <QObject>

#include "sim/simrobots.h"
#include "sim/simworld.h"

class QTimer;

namespace tandem {

/**
 * @brief The follower's camera in the simulated world: renders what it sees at a frame rate,
 *        off the caller's thread, and hands each frame out after the camera's pipeline delay.
 *
 * A frame is captured from the robots' poses at its tick and emitted `delayMs` later, as the
 * real camera's capture and processing delay it (BRIEF §3: 250 ms). When a render is still
 * running at the next tick, that tick is skipped: frames never queue up.
 */
class SimCameraStreamer : public QObject
{
    Q_OBJECT

public:
    SimCameraStreamer(const SimRobots& robots, std::uint32_t seed, QObject* parent = nullptr);
    ~SimCameraStreamer() override;

    void setFrameRate(double fps);
    void setDelayMs(int delayMs);
    void setJpegQuality(int quality);
    void start();
    void stop();

    std::uint64_t framesRendered() const { return m_rendered; }
    std::uint64_t ticksSkipped() const { return m_skipped; }

Q_SIGNALS:
    /**
     * @brief A frame, `delayMs` after its capture.
     * @param jpeg the frame as JPEG
     * @param captureMs the robots' clock at capture
     */
    void frameReady(const QByteArray& jpeg, qint64 captureMs);

private:
    void capture();

    const SimRobots& m_robots;
    SimWorld m_world;
    QTimer* m_timer = nullptr;
    int m_delayMs = 250;
    int m_quality = 85;
    std::future<void> m_render;
    std::atomic<bool> m_busy{false};
    int m_frameIndex = 0;
    std::uint64_t m_rendered = 0;
    std::uint64_t m_skipped = 0;
};

} // namespace tandem
