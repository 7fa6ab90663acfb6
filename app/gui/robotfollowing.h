#pragma once

#include <QObject>

class QAction;

namespace tandem {

class FollowPanel;
class LiveSession;
class RobotConnection;
class RobotFollower;

/**
 * @brief Robot > Follow with the Robot: the connected Wifibot follows the leader that the live
 *        source (its camera) sees, with the Follow dock's settings.
 *
 * The glue between the window's parts and RobotFollower: it starts only with a camera or a
 * stream running and the robot connected, gives way while the Teleoperation dock drives, shows
 * each period's step in the Follow dock and keeps its action ticked as following is.
 */
class RobotFollowing : public QObject
{
    Q_OBJECT

public:
    RobotFollowing(RobotConnection* robot, LiveSession* session, FollowPanel* followPanel,
        QObject* parent = nullptr);

    /** @brief The checkable action (F6). */
    QAction* action() const { return m_action; }
    RobotFollower* follower() const { return m_follower; }
    bool isFollowing() const;
    /**
     * @brief Follows with the connected Wifibot through the live source, a command every 50 ms.
     * @return false (with a status message) without a live camera or stream, or a robot
     */
    bool start();
    /** @brief Stops the robot and ends following, if it follows. */
    void stop();
    /** @brief The Follow dock moved: the robot follows with it from its next period. */
    void applyFollow();

Q_SIGNALS:
    void statusMessage(const QString& message);

private:
    RobotConnection* m_robot;
    LiveSession* m_session;
    RobotFollower* m_follower = nullptr;
    QAction* m_action = nullptr;
};

} // namespace tandem
