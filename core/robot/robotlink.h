#pragma once

#include <QObject>
#include <QString>

#include "robot/wifibotprotocol.h"

namespace tandem {

/**
 * @brief A connection to a Wifibot: the real one over TCP, or the simulated one in-process.
 *
 * Speeds are wheel speeds in ticks per 50 ms, negative backwards, at most 360. Every reply the
 * robot sends (odometry, speeds, battery, IR) comes out of replyReceived().
 */
class RobotLink : public QObject
{
    Q_OBJECT

public:
    enum class State
    {
        Disconnected,
        Connecting,
        Connected,
        Lost ///< was connected, the robot stopped answering
    };
    Q_ENUM(State)

    using QObject::QObject;

    /** @brief Starts connecting; stateChanged() tells how it goes. */
    virtual void open() = 0;
    /** @brief Stops the robot and disconnects. */
    virtual void close() = 0;
    /** @brief The wheel speeds to send from now on. */
    virtual void setSpeeds(int left, int right) = 0;
    /** @brief Zero speeds, at once. */
    virtual void stop() = 0;
    virtual State state() const = 0;
    /** @brief What the link talks to, for the status bar. */
    virtual QString description() const = 0;
    /**
     * @brief How old the state of the newest reply is, ms: since the command it answers was
     *        sent. -1 when not known; a link in the same process answers at once (0).
     */
    virtual qint64 replyLagMs() const { return 0; }

Q_SIGNALS:
    void stateChanged(tandem::RobotLink::State state);
    void replyReceived(const tandem::wifibot::Reply& reply);
};

} // namespace tandem
