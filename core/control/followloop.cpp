#include "control/followloop.h"

#include <cmath>

namespace tandem {

TelemetryRow FollowTick::telemetry() const
{
    TelemetryRow t;
    t.tS = tS;
    t.step = period;
    t.leftCommand = command.left;
    t.rightCommand = command.right;
    t.leftOdometry = leftOdometryTicks;
    t.rightOdometry = rightOdometryTicks;
    t.rawDistanceCm = step.rawDistanceCm;
    t.rawOffsetCm = step.rawOffsetCm;
    t.ekfDistanceCm = step.ekfDistanceCm;
    t.ekfOffsetCm = step.ekfOffsetCm;
    return t;
}

FollowLoop::FollowLoop(const FollowOptions& options, const WifibotModel& model)
    : m_model(model)
    , m_controller(options)
    , m_odometry(model.ticksPerMetre)
{ }

void FollowLoop::addReply(const wifibot::Reply& reply, double measuredS)
{
    m_leftOdometry = reply.leftOdometry;
    m_rightOdometry = reply.rightOdometry;
    m_lastReplyS = measuredS;
    if (const auto motion = m_odometry.add(reply, measuredS)) {
        m_wheels = motion;
    }
}

FollowTick FollowLoop::step()
{
    FollowTick tick;
    tick.period = m_period;
    tick.tS = nextStepS();
    tick.measurement = std::exchange(m_measurement, std::nullopt);
    if (m_wheels && nextStepS() - m_lastReplyS > kStaleOdometryS) {
        m_wheels.reset(); // no reply for a while: nothing says the robot still moves
        m_odometry.reset();
    }
    tick.wheels = m_wheels;
    tick.leftOdometryTicks = m_leftOdometry;
    tick.rightOdometryTicks = m_rightOdometry;
    tick.step = m_controller.step(
        m_wheels ? m_wheels->leftCmS : 0.0, m_wheels ? m_wheels->rightCmS : 0.0, tick.measurement);
    if (m_controller.options().driving) {
        tick.command = commandOf(tick.step.leftCmS, tick.step.rightCmS, m_model, &tick.guarded);
    }
    ++m_period;
    return tick;
}

int FollowLoop::advanceTo(double nowS, const std::function<void(const FollowTick&)>& onTick)
{
    int stepped = 0;
    while (nextStepS() < nowS) {
        const FollowTick tick = step();
        if (onTick) {
            onTick(tick);
        }
        ++stepped;
    }
    return stepped;
}

wifibot::Command FollowLoop::commandOf(
    double leftCmS, double rightCmS, const WifibotModel& model, bool* guarded)
{
    // Ticks per period of a wheel speed; NaN and anything past the limit are refused.
    const auto ticksOf = [&model](double cmS, int* ticks) {
        const double t = model.ticksOfSpeed(cmS / 100.0);
        if (!std::isfinite(t) || std::fabs(t) > model.maxSpeedTicks + 0.5) {
            return false;
        }
        *ticks = int(std::lround(t));
        return true;
    };
    wifibot::Command command;
    const bool ok = ticksOf(leftCmS, &command.left) && ticksOf(rightCmS, &command.right);
    if (guarded) {
        *guarded = !ok;
    }
    return ok ? command : wifibot::Command{};
}

} // namespace tandem
