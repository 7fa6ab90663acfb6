#include "sim/simrobotlink.h"

#include <algorithm>

namespace tandem {

SimRobotLink::SimRobotLink(SimSession& session, QObject* parent)
    : RobotLink(parent)
    , m_session(session)
{ }

QString SimRobotLink::description() const
{
    return QStringLiteral("simulated Wifibot (in-process)");
}

void SimRobotLink::setState(State state)
{
    if (state != m_state) {
        m_state = state;
        Q_EMIT stateChanged(state);
    }
}

void SimRobotLink::open()
{
    setState(State::Connected);
}

void SimRobotLink::close()
{
    if (m_state == State::Connected) {
        stop();
    }
    setState(State::Disconnected);
}

void SimRobotLink::setSpeeds(int left, int right)
{
    m_command.left = std::clamp(left, -wifibot::kMaxSpeed, wifibot::kMaxSpeed);
    m_command.right = std::clamp(right, -wifibot::kMaxSpeed, wifibot::kMaxSpeed);
}

void SimRobotLink::stop()
{
    m_command.left = 0;
    m_command.right = 0;
    send(m_command);
}

void SimRobotLink::controlStep()
{
    send(m_command);
}

void SimRobotLink::send(const wifibot::Command& command)
{
    if (m_state != State::Connected) {
        return;
    }
    // Through the wire format, both ways, as the TCP link does.
    const auto frame = wifibot::encodeCommand(command);
    for (const wifibot::Command& c : m_parser.feed(frame.data(), frame.size())) {
        m_session.robots().command(c, m_session.nowMs());
        const auto bytes = wifibot::encodeReply(m_session.robots().reply());
        for (const wifibot::Reply& r : m_replies.feed(bytes.data(), bytes.size())) {
            Q_EMIT replyReceived(r);
        }
    }
}

} // namespace tandem
