#pragma once

#include <QElapsedTimer>

namespace tandem {

/**
 * @brief The GUI thread's time in the paint events of the widgets that count theirs (the live
 *        view, the plots), so that a frame's measured cost can include the paints the event
 *        loop does after the frame's slot returned.
 *
 * A widget counts a paint with a Scope at the top of its paintEvent(). GUI thread only.
 */
class PaintClock
{
public:
    /** @brief Adds the time until it is destroyed to the total. */
    class Scope
    {
    public:
        Scope() { m_timer.start(); }
        ~Scope() { s_totalNs += m_timer.nsecsElapsed(); }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        QElapsedTimer m_timer;
    };

    /** @brief The time spent in counted paints since the start, nanoseconds. */
    static qint64 totalNs() { return s_totalNs; }

private:
    static inline qint64 s_totalNs = 0;
};

} // namespace tandem
