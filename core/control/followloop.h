#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "control/followcontroller.h"
#include "robot/odometry.h"
#include "robot/wifibotprotocol.h"
#include "robot/wifibotmodel.h"
#include "video/sessionformat.h"

namespace tandem {

/** @brief One control period of a FollowLoop: what it used, computed and sent. */
struct FollowTick
{
    int period = 0; ///< 0, 1, 2, ... since the loop started
    double tS = 0;  ///< the period's time on the loop's clock, period × T
    FollowStep step;
    /** What the robot is to drive, ticks per period: the controller's speeds, or a stop when
     *  guarded or not driving. */
    wifibot::Command command;
    /** The controller's speeds were not finite, or beyond the robot's limit: a stop instead. */
    bool guarded = false;
    /** The detection this period used, if a new one came since the last period. */
    std::optional<FollowMeasurement> measurement;
    /** The wheel motion (odometry) the controller was given; none before two replies. */
    std::optional<WheelMotion> wheels;
    std::int32_t leftOdometryTicks = 0; ///< the newest reply's cumulative odometry
    std::int32_t rightOdometryTicks = 0;

    /** @brief The period as a telemetry row; the frame and truth fields are the caller's. */
    TelemetryRow telemetry() const;
};

/**
 * @brief The follow loop (paper §5), one for every caller: the simulated world, the window's
 *        live sources, a real Wifibot from the window or from `tandem-cli follow --host`.
 *
 * Callers differ only in where frames and replies come from and where commands go:
 * - addMeasurement() with each frame's detection (measureDecision()); the newest one waiting
 *   is the next period's measurement, whatever the frame rate;
 * - addReply() with each of the robot's replies and the time its state was measured (its
 *   arrival less its age, TcpRobotLink::replyLagMs()), so network jitter does not reach the
 *   odometry; without a robot (a camera standing still) there are none and the wheels are 0;
 * - step() every control period T (50 ms, WifibotModel::controlPeriodS), or advanceTo() with
 *   the clock of a source that has time stamps (a video, a recording), which steps every
 *   period due. The EKFs' period and their 5-step delay are thereby the same at any frame rate.
 *
 * A period's command is the controller's wheel speeds in ticks through one limit, the robot's
 * (WifibotModel::maxSpeedTicks); a speed that is not finite or beyond the limit becomes a stop
 * (FollowTick::guarded), so no NaN ever becomes a wheel command. The loop keeps nothing per
 * period: its memory stays flat however long it runs.
 */
class FollowLoop
{
public:
    explicit FollowLoop(const FollowOptions& options = {}, const WifibotModel& model = {});

    /** @brief New follow settings from the next period on (FollowController::setOptions). */
    void setOptions(const FollowOptions& options) { m_controller.setOptions(options); }
    const FollowOptions& options() const { return m_controller.options(); }
    /** @brief The controller, for callers that adjust it between periods. */
    FollowController& controller() { return m_controller; }
    const WifibotModel& model() const { return m_model; }

    /** @brief A frame's detection: the next period's measurement unless a newer one comes. */
    void addMeasurement(const FollowMeasurement& measurement) { m_measurement = measurement; }

    /**
     * @brief A reply of the robot.
     * @param measuredS when the reply's state was measured, on the loop's clock (seconds):
     *        its arrival less its age
     */
    void addReply(const wifibot::Reply& reply, double measuredS);

    /** @brief Wheel motion older than this (s) is no longer the robot's: the wheels count as 0
     *         (replies stopped: following ended, the link went). */
    static constexpr double kStaleOdometryS = 0.25;

    /** @brief One control period: the controller on the newest measurement and odometry. */
    FollowTick step();

    /**
     * @brief Steps every period whose time is before @p nowS (none when the next is not due),
     *        for callers whose clock is a source's time stamps.
     * @return the number of periods stepped
     */
    int advanceTo(double nowS, const std::function<void(const FollowTick&)>& onTick);

    /** @brief The time of the next period, seconds on the loop's clock. */
    double nextStepS() const { return m_period * m_model.controlPeriodS; }
    int periods() const { return m_period; }

    /**
     * @brief Wheel speeds (cm/s) as a command in ticks per period, the robot's limit applied.
     * @param guarded set when a speed was not finite or beyond the limit: the command is a stop
     */
    static wifibot::Command commandOf(
        double leftCmS, double rightCmS, const WifibotModel& model, bool* guarded);

private:
    WifibotModel m_model;
    FollowController m_controller;
    OdometryTracker m_odometry;
    std::optional<FollowMeasurement> m_measurement;
    std::optional<WheelMotion> m_wheels;
    double m_lastReplyS = 0; ///< when the newest reply's state was measured
    std::int32_t m_leftOdometry = 0;
    std::int32_t m_rightOdometry = 0;
    int m_period = 0;
};

} // namespace tandem
