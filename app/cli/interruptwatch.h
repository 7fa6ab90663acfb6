#pragma once

#include <csignal>
#include <functional>
#include <optional>

#include <QSocketNotifier>

namespace tandem::cli {

/**
 * @brief While it lives, SIGINT and SIGTERM reach the event loop through a self-pipe read by a
 *        QSocketNotifier and call the onInterrupt() handler there; the previous handlers come
 *        back when it goes. The commands that drive a robot stop it with a last stop frame.
 */
class InterruptWatch
{
public:
    /** @param command the subcommand's name, for the warning when no pipe can be made */
    explicit InterruptWatch(const char* command);
    ~InterruptWatch();
    InterruptWatch(const InterruptWatch&) = delete;
    InterruptWatch& operator=(const InterruptWatch&) = delete;

    /** @brief Called in the event loop with the first signal that came. */
    void onInterrupt(std::function<void(int)> handler) { m_onSignal = std::move(handler); }
    /** @brief The first signal that came, 0 when none. */
    int signal() const { return m_signal; }

private:
    std::optional<QSocketNotifier> m_notifier;
    std::function<void(int)> m_onSignal;
    struct sigaction m_oldInt = {};
    struct sigaction m_oldTerm = {};
    int m_signal = 0;
};

} // namespace tandem::cli
