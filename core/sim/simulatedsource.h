#pragma once

#include "sim/simsession.h"
#include "video/framesource.h"

namespace tandem {

/**
 * @brief The simulated camera as a frame source: each read() gives the next frame at the
 *        camera's rate, delayed by its pipeline, with the truth of that frame kept aside.
 *
 * With advancesClock (the default) each read() first moves the session's clock on by one frame
 * period, so the source alone plays the world; a closed loop that moves the clock itself turns
 * it off and reads when a frame is due.
 */
class SimulatedSource final : public FrameSource
{
public:
    explicit SimulatedSource(SimSession& session, bool advancesClock = true);

    bool read(Frame& frame) override;
    QString errorString() const override { return {}; }
    QString description() const override;

    /** @brief The truth of the frame the last read() returned. */
    const SimFrame& lastFrame() const { return m_last; }
    std::int64_t lastCaptureMs() const { return m_lastCaptureMs; }

private:
    SimSession& m_session;
    bool m_advancesClock;
    int m_index = 0;
    SimFrame m_last;
    std::int64_t m_lastCaptureMs = 0;
};

} // namespace tandem
