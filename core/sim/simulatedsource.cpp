#include "sim/simulatedsource.h"

#include <cmath>

namespace tandem {

SimulatedSource::SimulatedSource(SimSession& session, bool advancesClock)
    : m_session(session)
    , m_advancesClock(advancesClock)
{ }

QString SimulatedSource::description() const
{
    return QStringLiteral("simulated camera (%1 fps, %2 ms delay)")
        .arg(m_session.options().cameraFps)
        .arg(m_session.options().cameraDelayMs);
}

bool SimulatedSource::read(Frame& frame)
{
    if (m_advancesClock && m_index > 0) {
        m_session.advance(std::llround(1000.0 / m_session.options().cameraFps));
    }
    m_last = m_session.cameraFrame(&m_lastCaptureMs);
    frame.image = m_last.image;
    frame.index = m_index++;
    frame.timestampS = double(m_session.nowMs()) / 1000.0;
    frame.name.clear();
    return true;
}

} // namespace tandem
