#pragma once

#include <functional>
#include <optional>

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>

#include "control/followcontroller.h"
#include "robot/odometry.h"
#include "robot/robotlink.h"

class QTimer;

namespace tandem {

struct LiveFrame;

/**
 * @brief Follows with a real Wifibot: the newest detection of a live source (its camera) and
 *        the link's odometry into the follow controller every 50 ms, its command to the link.
 *
 * Runs on the GUI thread, where the link lives; the controller costs microseconds a period.
 * The robot is stopped when following is switched off, the link is lost or replaced, the
 * source ends, and when this object goes. A frozen GUI stops the robot too: the link turns a
 * command not refreshed within its deadman into a stop.
 */
class RobotFollower : public QObject
{
    Q_OBJECT

public:
    explicit RobotFollower(QObject* parent = nullptr);
    ~RobotFollower() override;

    /** @brief Starts following through @p link (stops the previous one). */
    void start(RobotLink* link, const FollowOptions& options);
    /** @brief Stops the robot and ends following. */
    void stop();
    bool isFollowing() const { return m_link != nullptr; }
    /** @brief Set point, gains, filter, driving, from the next period. */
    void setOptions(const FollowOptions& options);
    /** @brief A frame of the camera source: its detection is the next period's measurement. */
    void addFrame(const LiveFrame& frame);

    /** @brief The last period's step (what was sent), if any. */
    const std::optional<FollowStep>& lastStep() const { return m_last; }
    int periods() const { return m_periods; }
    /** @brief While @p yield returns true (teleoperation driving), no command is sent. */
    void setYield(std::function<bool()> yield) { m_yield = std::move(yield); }

Q_SIGNALS:
    void stepped(const tandem::FollowStep& step);

private:
    void tick();

    QPointer<RobotLink> m_link;
    QTimer* m_timer = nullptr;
    FollowController m_controller;
    OdometryTracker m_odometry;
    QElapsedTimer m_clock;
    std::optional<WheelMotion> m_wheels;
    std::optional<FollowMeasurement> m_measurement;
    std::optional<FollowStep> m_last;
    int m_periods = 0;
    std::function<bool()> m_yield;
};

} // namespace tandem
