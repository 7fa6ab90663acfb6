#pragma once

#include <functional>
#include <optional>

#include <QObject>
#include <QPointer>

#include "control/followloop.h"
#include "robot/robotlink.h"

namespace tandem {

class LiveSource;

/**
 * @brief Follows with a real Wifibot: the GUI's end of the follow loop that a live source (the
 *        robot's camera) runs on its thread.
 *
 * The robot's replies go to the source's FollowLoop with their age; every period's command
 * comes back here and goes to the link, which lives on the GUI thread. Nothing here steps a
 * controller of its own: the estimates the window shows and records are those of the loop that
 * drives. The robot is stopped when following is switched off, the link is lost or replaced,
 * the source ends, and when this object goes. A frozen run stops the robot too: the link turns a
 * command not refreshed within its deadman into a stop.
 */
class RobotFollower : public QObject
{
    Q_OBJECT

public:
    explicit RobotFollower(QObject* parent = nullptr);
    ~RobotFollower() override;

    /** @brief Starts following through @p link with @p source's loop (stops the last one). */
    void start(RobotLink* link, LiveSource* source, const FollowOptions& options);
    /** @brief Stops the robot and ends following. */
    void stop();
    bool isFollowing() const { return m_link != nullptr; }
    /** @brief Set point, gains, filter, driving, from the next period. */
    void setOptions(const FollowOptions& options);

    /** @brief The last period's step (what was sent), if any. */
    const std::optional<FollowStep>& lastStep() const { return m_last; }
    int periods() const { return m_periods; }
    /** @brief While @p yield returns true (teleoperation driving), no command is sent. */
    void setYield(std::function<bool()> yield) { m_yield = std::move(yield); }

Q_SIGNALS:
    void stepped(const tandem::FollowStep& step);

private:
    /** A period of the loop, on the GUI thread: its command to the robot. */
    void drive(const FollowTick& tick);

    QPointer<RobotLink> m_link;
    QPointer<LiveSource> m_source;
    std::optional<FollowStep> m_last;
    int m_periods = 0;
    std::function<bool()> m_yield;
};

} // namespace tandem
