#include "robotfollowing.h"

#include <QAction>
#include <QSignalBlocker>

#include "followpanel.h"
#include "livesession.h"
#include "livesource.h"
#include "robotconnection.h"
#include "robotfollower.h"
#include "teleoppanel.h"

namespace tandem {

RobotFollowing::RobotFollowing(
    RobotConnection* robot, LiveSession* session, FollowPanel* followPanel, QObject* parent)
    : QObject(parent)
    , m_robot(robot)
    , m_session(session)
{
    m_follower = new RobotFollower(this);
    m_follower->setYield([this] { return m_robot->panel() && m_robot->panel()->isDriving(); });
    connect(m_follower, &RobotFollower::stepped, followPanel, &FollowPanel::showStep);
    m_action = new QAction(tr("&Follow with the Robot"), this);
    m_action->setCheckable(true);
    m_action->setShortcut(QKeySequence(Qt::Key_F6));
    m_action->setToolTip(tr("The connected Wifibot follows the leader its camera "
                            "(the live source) sees, with the Follow dock's settings"));
    connect(m_action, &QAction::toggled, this, [this](bool on) {
        if (on && !start()) {
            const QSignalBlocker block(m_action);
            m_action->setChecked(false);
        } else if (!on) {
            stop();
        }
    });
}

bool RobotFollowing::isFollowing() const
{
    return m_follower->isFollowing();
}

bool RobotFollowing::start()
{
    RobotLink* link = m_robot->link();
    auto* source = qobject_cast<LiveSource*>(m_session->run());
    // A camera or a stream: a file's clock is its time stamps, the robot's the wall's.
    if (!source || !m_session->isLive() || !source->captureStatus()) {
        Q_EMIT statusMessage(
            tr("Follow with the robot: open its camera first (Sources > MJPEG Stream...)"));
        return false;
    }
    if (!link || link->state() != RobotLink::State::Connected) {
        Q_EMIT statusMessage(tr("Follow with the robot: connect to it first (Robot menu)"));
        return false;
    }
    m_follower->start(link, source, m_session->sourceFollowOptions());
    if (!m_action->isChecked()) {
        const QSignalBlocker block(m_action);
        m_action->setChecked(true);
    }
    Q_EMIT statusMessage(tr("Following with %1").arg(link->description()));
    return true;
}

void RobotFollowing::stop()
{
    if (!m_follower->isFollowing()) {
        return;
    }
    m_follower->stop();
    const QSignalBlocker block(m_action);
    m_action->setChecked(false);
}

void RobotFollowing::applyFollow()
{
    m_follower->setOptions(m_session->sourceFollowOptions());
}

} // namespace tandem
