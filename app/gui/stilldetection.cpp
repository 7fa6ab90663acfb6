#include "stilldetection.h"

#include <QCoreApplication>
#include <QPointer>
#include <QThreadPool>

#include "detection/detector.h"
#include "livesession.h"
#include "thresholdspanel.h"
#include "workerguard.h"

namespace tandem {

StillDetection::StillDetection(
    const ThresholdsPanel* thresholds, const LiveSession* session, QObject* parent)
    : QObject(parent)
    , m_thresholds(thresholds)
    , m_session(session)
{ }

bool StillDetection::isLive() const
{
    return m_session->isLive();
}

void StillDetection::setDetector(std::shared_ptr<Detector> detector)
{
    m_detector = std::move(detector);
}

void StillDetection::applySearch(const SearchOptions& options)
{
    if (!m_detector) {
        return;
    }
    if (m_busy) {
        m_searchPending = true; // the detector is in use: applied (and run) when it is done
        return;
    }
    SearchOptions still = options;
    still.tracking = false; // still images: every run is an acquisition
    m_detector->setSearchOptions(still);
    if (!isLive()) {
        run();
    }
}

void StillDetection::applyDecision(const DecisionOptions& options)
{
    if (!m_detector) {
        return;
    }
    if (m_busy) {
        m_thresholdsPending = true; // the detector is in use: applied when it is done
        return;
    }
    m_detector->setDecisionOptions(options);
    // A still image: decide again at once from the cached raw hits.
    if (!isLive() && m_last) {
        FrameDetection again = *m_last;
        again.decision = m_detector->redecide(again);
        Q_EMIT detected(again);
    }
}

void StillDetection::run()
{
    if (!m_detector || m_image.empty()) {
        return;
    }
    if (m_busy) {
        m_rerun = true; // the newest request wins; it starts when the running one ends
        return;
    }
    m_busy = true;
    Q_EMIT statusMessage(tr("Detecting..."));
    // Detection runs off the GUI thread; the result comes back through the event loop.
    QPointer<StillDetection> self(this);
    auto detector = m_detector;
    cv::Mat image = m_image;
    QThreadPool::globalInstance()->start([self, detector, image] {
        FrameDetection result;
        const QString error = runGuarded(tr("Detection"), [&] {
            detector->reset();
            result = detector->detect(image);
        });
        if (!error.isEmpty()) {
            // The detection ends with its message; the window goes on.
            QMetaObject::invokeMethod(
                qApp,
                [self, error] {
                    if (self) {
                        self->m_busy = false;
                        self->m_rerun = false;
                        // Settings moved meanwhile still reach the detector.
                        if (self->m_thresholdsPending && self->m_detector) {
                            self->m_detector->setDecisionOptions(
                                self->m_thresholds->decisionOptions());
                        }
                        if (self->m_searchPending && self->m_detector) {
                            self->m_detector->setSearchOptions(self->m_thresholds->searchOptions());
                        }
                        self->m_thresholdsPending = false;
                        self->m_searchPending = false;
                        Q_EMIT self->statusMessage(error);
                    }
                },
                Qt::QueuedConnection);
            return;
        }
        QMetaObject::invokeMethod(
            qApp,
            [self, detector, result]() mutable {
                if (!self) {
                    return;
                }
                self->m_busy = false;
                const bool moved = self->m_thresholdsPending;
                if (moved) {
                    self->m_thresholdsPending = false;
                    // The detector now in use (setDetector() may have replaced this one).
                    const DecisionOptions decision = self->m_thresholds->decisionOptions();
                    self->m_detector->setDecisionOptions(decision);
                    if (detector != self->m_detector) {
                        detector->setDecisionOptions(decision);
                    }
                }
                if (self->isLive()) {
                    // A live run started meanwhile: the still result and reruns are moot.
                    self->m_searchPending = false;
                    self->m_rerun = false;
                    return;
                }
                if (self->m_searchPending) {
                    self->m_searchPending = false;
                    self->m_rerun = false;
                    // A new detection with the new search settings (a live run has them
                    // already: the window gave them when they moved).
                    self->applySearch(self->m_thresholds->searchOptions());
                    return;
                }
                if (self->m_rerun) {
                    self->m_rerun = false;
                    self->run();
                    return;
                }
                if (detector == self->m_detector) {
                    if (moved) {
                        result.decision = detector->redecide(result);
                    }
                    Q_EMIT self->detected(result);
                }
            },
            Qt::QueuedConnection);
    });
}

} // namespace tandem
