#pragma once

#include <memory>
#include <optional>

#include <opencv2/core/mat.hpp>

#include <QObject>

#include "detection/detectionresult.h"
#include "detection/searchoptions.h"

namespace tandem {

class Detector;
class LiveSession;
class ThresholdsPanel;

/**
 * @brief The still image's detection: the cascades run off the GUI thread, one run at a time.
 *
 * A request while a run goes is kept (the newest wins) and starts when it ends; thresholds or
 * search settings moved meanwhile reach the detector then. The last detection shown is kept:
 * new thresholds re-decide its cached raw hits at once, with no new detection. Nothing here
 * waits: the result comes back through the event loop as detected().
 */
class StillDetection : public QObject
{
    Q_OBJECT

public:
    /**
     * @param thresholds the settings a run that ends applies when they moved meanwhile
     * @param session a live run makes a still result and its reruns moot
     */
    StillDetection(
        const ThresholdsPanel* thresholds, const LiveSession* session, QObject* parent = nullptr);

    /** @brief The still detector (null until cascades are set); replaced, not waited for. */
    void setDetector(std::shared_ptr<Detector> detector);
    const std::shared_ptr<Detector>& detector() const { return m_detector; }
    /** @brief The image the next run() detects in (a still image or the last live frame). */
    void setImage(const cv::Mat& image) { m_image = image; }
    /** @brief Runs the cascades on the image, now or when the running detection ends. */
    void run();
    bool isBusy() const { return m_busy; }

    /** @brief Keeps @p detection as the one shown (its raw hits, for new thresholds). */
    void keep(const FrameDetection& detection) { m_last = detection; }
    /** @brief Forgets the detection shown (a live one must never be re-decided). */
    void forget() { m_last.reset(); }
    const std::optional<FrameDetection>& lastDetection() const { return m_last; }

    /** @brief New thresholds: the kept detection re-decided at once (when not live). */
    void applyDecision(const DecisionOptions& options);
    /** @brief New search settings: a new detection at once (when not live). */
    void applySearch(const SearchOptions& options);

Q_SIGNALS:
    /** Emitted with a detection (or a re-decision) of the still image to show. */
    void detected(const tandem::FrameDetection& detection);
    void statusMessage(const QString& message);

private:
    bool isLive() const;

    const ThresholdsPanel* m_thresholds;
    const LiveSession* m_session;
    std::shared_ptr<Detector> m_detector;
    cv::Mat m_image;
    std::optional<FrameDetection> m_last;
    bool m_busy = false;
    bool m_rerun = false;
    bool m_thresholdsPending = false;
    bool m_searchPending = false;
};

} // namespace tandem
