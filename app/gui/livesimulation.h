#pragma once

#include <atomic>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <QObject>
#include <QString>

#include "control/followcontroller.h"
#include "detection/detectionresult.h"
#include "sim/followsimulation.h"

namespace tandem {

/** @brief One camera frame of the live run with what the follower made of it. */
struct LiveFrame
{
    cv::Mat image; ///< 8-bit BGR, as the detector saw it
    FrameDetection detection;
    FollowStep step;           ///< the control period the frame arrived in
    double tS = 0;             ///< simulated time of that period
    double trueDistanceCm = 0; ///< now, in the simulation
    double trueOffsetCm = 0;
    double trueYawDeg = 0;
    std::optional<double> estimatedYawDeg;
    std::optional<cv::Rect> trueBox; ///< the leader's true box in the image, when visible
};

/**
 * @brief The simulated world live: the leader circling, the follower following through the
 *        shipped cascades, the EKFs and the controller, in real time on a thread of its own.
 *
 * The newest frame wins: the thread leaves it in a one-frame mailbox and asks the GUI thread
 * to take it; a frame replaced before the GUI took it is counted as dropped. frameReady() is
 * emitted on the thread the object lives in (the GUI's).
 */
class LiveSimulation : public QObject
{
    Q_OBJECT

public:
    explicit LiveSimulation(QObject* parent = nullptr);
    ~LiveSimulation() override;

    /**
     * @brief Starts the run with @p options (realTimeFactor and stop are set here).
     * @return false when it is already running
     */
    bool start(FollowSimulationOptions options);
    /** @brief Ends the run and waits for its thread. */
    void stop();
    bool isRunning() const { return m_thread.joinable(); }

    /** @brief Frames the thread produced, frames replaced before the GUI took them. */
    int produced() const { return m_produced.load(); }
    int dropped() const { return m_dropped.load(); }
    /** @brief The detection times of the frames so far, ms. */
    std::vector<double> detectMs() const;
    /** @brief Why the run ended early, empty if it did not. */
    QString errorString() const;
    /** @brief Thresholds for the next frame on (any thread). */
    void setDecisionOptions(const DecisionOptions& options);

Q_SIGNALS:
    void frameReady(const tandem::LiveFrame& frame);
    /** Emitted when the run ends (its duration, stop(), or an error). */
    void finished();

private:
    void deliver();

    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    mutable std::mutex m_mutex;
    std::optional<LiveFrame> m_mailbox;
    bool m_deliveryPending = false;
    std::vector<double> m_detectMs;
    std::optional<DecisionOptions> m_pendingDecision; ///< set by the GUI, taken by the run
    QString m_error;
    std::atomic<int> m_produced{0};
    std::atomic<int> m_dropped{0};
};

} // namespace tandem

Q_DECLARE_METATYPE(tandem::LiveFrame)
