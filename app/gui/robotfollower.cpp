#include "robotfollower.h"

#include <algorithm>
#include <cmath>

#include <QTimer>

#include "liverun.h"
#include "robot/wifibotmodel.h"

namespace tandem {

RobotFollower::RobotFollower(QObject* parent)
    : QObject(parent)
    , m_timer(new QTimer(this))
{
    m_timer->setInterval(50); // the control period
    m_timer->setTimerType(Qt::PreciseTimer);
    connect(m_timer, &QTimer::timeout, this, &RobotFollower::tick);
}

RobotFollower::~RobotFollower()
{
    stop();
}

void RobotFollower::start(RobotLink* link, const FollowOptions& options)
{
    stop();
    if (!link) {
        return;
    }
    m_link = link;
    m_controller = FollowController(options);
    m_odometry.reset();
    m_wheels.reset();
    m_measurement.reset();
    m_last.reset();
    m_periods = 0;
    m_clock.start();
    connect(link, &RobotLink::replyReceived, this, [this](const wifibot::Reply& reply) {
        if (const auto motion = m_odometry.add(reply, m_clock.elapsed() / 1000.0)) {
            m_wheels = motion;
        }
    });
    connect(link, &RobotLink::stateChanged, this, [this](RobotLink::State state) {
        if (state != RobotLink::State::Connected) {
            stop(); // lost: never drive on after a reconnect without being asked again
        }
    });
    m_timer->start();
}

void RobotFollower::stop()
{
    m_timer->stop();
    if (m_link) {
        disconnect(m_link, nullptr, this, nullptr);
        m_link->stop();
    }
    m_link = nullptr;
}

void RobotFollower::setOptions(const FollowOptions& options)
{
    m_controller.setOptions(options);
    if (!options.driving && m_link) {
        m_link->stop();
    }
}

void RobotFollower::addFrame(const LiveFrame& frame)
{
    if (frame.measurement) {
        m_measurement = frame.measurement;
    }
}

void RobotFollower::tick()
{
    if (!m_link || m_link->state() != RobotLink::State::Connected) {
        return;
    }
    const FollowStep step = m_controller.step(
        m_wheels ? m_wheels->leftCmS : 0.0, m_wheels ? m_wheels->rightCmS : 0.0, m_measurement);
    m_measurement.reset();
    ++m_periods;
    m_last = step;
    const WifibotModel model;
    const auto ticks = [&model](double cmS) {
        return int(std::clamp(std::lround(model.ticksOfSpeed(cmS / 100.0)), -360L, 360L));
    };
    if (m_yield && m_yield()) {
        return; // the user drives (teleoperation): the robot is theirs
    }
    if (m_controller.options().driving) {
        m_link->setSpeeds(ticks(step.leftCmS), ticks(step.rightCmS));
    } else {
        m_link->stop();
    }
    Q_EMIT stepped(step);
}

} // namespace tandem
