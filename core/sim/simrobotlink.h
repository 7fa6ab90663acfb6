#pragma once

#include "robot/robotlink.h"
#include "sim/simsession.h"

namespace tandem {

/**
 * @brief The simulated follower through the robot-link interface, in-process.
 *
 * Like the TCP link it sends the current command once per control period: call
 * controlStep() after advancing the session by that period. Each command reaches the robots
 * through the same protocol bytes (encoded, then parsed) and the reply comes back the same way.
 */
class SimRobotLink final : public RobotLink
{
    Q_OBJECT

public:
    explicit SimRobotLink(SimSession& session, QObject* parent = nullptr);

    void open() override;
    void close() override;
    void setSpeeds(int left, int right) override;
    void stop() override;
    State state() const override { return m_state; }
    QString description() const override;

    /** @brief Sends the current command now (one control period has passed). */
    void controlStep();

private:
    void send(const wifibot::Command& command);
    void setState(State state);

    SimSession& m_session;
    wifibot::CommandParser m_parser;
    wifibot::ReplyParser m_replies;
    wifibot::Command m_command;
    State m_state = State::Disconnected;
};

} // namespace tandem
