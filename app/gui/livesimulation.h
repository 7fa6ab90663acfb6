#pragma once

#include <atomic>
#include <mutex>
#include <optional>

#include "liverun.h"
#include "sim/followsimulation.h"

namespace tandem {

/**
 * @brief The simulated world live: the leader circling, the follower following through the
 *        shipped cascades, the EKFs and the controller, in real time on a thread of its own.
 */
class LiveSimulation final : public LiveRun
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

    QString description() const override;

    /** @brief Follow the agent of identity @p id from the run's next frame on (several
     *         robots); returns at once. */
    void requestLeader(int id) { m_requestedLeader = id; }

protected:
    SessionSettings recordingSettings() const override;

private:
    mutable std::mutex m_mutex;
    FollowSimulationOptions m_options; ///< as started
    std::atomic<int> m_requestedLeader{-1};
};

} // namespace tandem
