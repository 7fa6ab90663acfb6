#include "capturestatelabel.h"

#include <optional>

#include <QTimer>

#include "livesession.h"
#include "livesource.h"

namespace tandem {

CaptureStateLabel::CaptureStateLabel(const LiveSession* session, QWidget* parent)
    : QLabel(parent)
    , m_session(session)
{
    setObjectName(QStringLiteral("captureState"));
    setStyleSheet(QStringLiteral("color: #c00000; font-weight: bold"));
    hide();
    auto* watch = new QTimer(this);
    watch->setInterval(200);
    connect(watch, &QTimer::timeout, this, &CaptureStateLabel::showCaptureState);
    watch->start();
}

void CaptureStateLabel::showCaptureState()
{
    const auto* source = qobject_cast<LiveSource*>(m_session->run());
    const std::optional<CaptureStatus> status
        = source ? source->captureStatus() : std::optional<CaptureStatus>();
    if (!status || status->state != CaptureState::Stalled) {
        hide();
        return;
    }
    setText(tr("camera stalled %1 s").arg(status->msSinceLastFrame / 1000.0, 0, 'f', 1));
    show();
}

} // namespace tandem
