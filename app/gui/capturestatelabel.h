#pragma once

#include <QLabel>

namespace tandem {

class LiveSession;

/**
 * @brief The status bar's warning of a live source's stall ("camera stalled 2.4 s"), shown
 *        while it lasts.
 *
 * Polled five times a second from the source's capture: a stall sends no frame, so no frame
 * can say so. Hidden for the simulation, a running source, or no run.
 */
class CaptureStateLabel : public QLabel
{
    Q_OBJECT

public:
    CaptureStateLabel(const LiveSession* session, QWidget* parent = nullptr);

private:
    void showCaptureState();

    const LiveSession* m_session;
};

} // namespace tandem
