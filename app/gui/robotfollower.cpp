#include "robotfollower.h"

#include <QMetaObject>

#include "livesource.h"

namespace tandem {

RobotFollower::RobotFollower(QObject* parent)
    : QObject(parent)
{ }

RobotFollower::~RobotFollower()
{
    stop();
}

void RobotFollower::start(RobotLink* link, LiveSource* source, const FollowOptions& options)
{
    stop();
    if (!link || !source) {
        return;
    }
    m_link = link;
    m_source = source;
    m_last.reset();
    m_periods = 0;
    source->setFollowOptions(options);
    connect(link, &RobotLink::replyReceived, this, [this](const wifibot::Reply& reply) {
        if (m_source && m_link) {
            m_source->addReply(reply, m_link->replyLagMs());
        }
    });
    connect(link, &RobotLink::stateChanged, this, [this](RobotLink::State state) {
        if (state != RobotLink::State::Connected) {
            stop(); // lost: never drive on after a reconnect without being asked again
        }
    });
    connect(source, &QObject::destroyed, this, &RobotFollower::stop);
    // Called on the source's thread; the command is sent from the GUI thread, where the link
    // lives. A call queued when this object goes is dropped with it.
    source->setTickSink([this](const FollowTick& tick) {
        QMetaObject::invokeMethod(
            this, [this, tick] { drive(tick); }, Qt::QueuedConnection);
    });
}

void RobotFollower::stop()
{
    if (m_source) {
        m_source->setTickSink({}); // no period reaches drive() after this
        disconnect(m_source, nullptr, this, nullptr);
    }
    m_source = nullptr;
    if (m_link) {
        disconnect(m_link, nullptr, this, nullptr);
        m_link->stop();
    }
    m_link = nullptr;
}

void RobotFollower::setOptions(const FollowOptions& options)
{
    if (m_source) {
        m_source->setFollowOptions(options);
    }
    if (!options.driving && m_link) {
        m_link->stop();
    }
}

void RobotFollower::drive(const FollowTick& tick)
{
    if (!m_link || m_link->state() != RobotLink::State::Connected) {
        return;
    }
    ++m_periods;
    m_last = tick.step;
    if (m_yield && m_yield()) {
        return; // the user drives (teleoperation): the robot is theirs
    }
    // A stop when not driving or when the loop's guard refused the controller's speeds.
    m_link->setSpeeds(tick.command.left, tick.command.right);
    Q_EMIT stepped(tick.step);
}

} // namespace tandem
