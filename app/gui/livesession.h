#pragma once

#include <optional>
#include <vector>

#include <QObject>

#include "sim/followsimulation.h"

class QWidget;

namespace tandem {

class FollowPanel;
class LiveRun;
struct LiveFrame;

/** @brief What the live view did so far, for the status bar and `tandem --quit-after`. */
struct LiveStats
{
    int frames = 0;         ///< frames shown
    int dropped = 0;        ///< frames the simulation made that the GUI never showed
    double detectMsP50 = 0; ///< median detection time of the frames made
    double guiMsP95 = 0;    ///< 95th percentile of the GUI thread's time per frame shown
};

/**
 * @brief The window's live run (a LiveSimulation or a LiveSource): its start, its end, the
 *        settings it runs with and what it did so far.
 *
 * The GUI thread never waits on a run: stop() asks the run to end and returns at once, the run
 * going when its thread has ended on its own; abandonEnding() lets go of the runs whose threads
 * a stalled source still holds when the window goes.
 */
class LiveSession : public QObject
{
    Q_OBJECT

public:
    /**
     * @param followPanel the Follow dock, whose settings the runs follow with
     * @param window the parent, and that of the message saying why a run stopped
     */
    LiveSession(FollowPanel* followPanel, QWidget* window);

    /** @brief The live run, if any (it may have ended on its own). */
    LiveRun* run() const { return m_run; }
    /** @brief A run is there and its thread has not ended. */
    bool isLive() const;
    /** @brief A stopped run's thread has not ended yet (a stalled stream holds it). */
    bool hasRunsEnding() const;
    /**
     * @brief Makes @p run (not started yet) the live run, owned here, ending the last one: its
     *        frames come as frameReady(), its end on its own as ended(). The caller starts it.
     */
    void start(LiveRun* run);
    /** @brief Ends the live run, if any; returns at once: the run's thread ends on its own. */
    void stop();
    /** @brief For the window going: the runs whose threads have not ended are let go. */
    void abandonEnding();

    /** @brief What File > Simulated World runs; the Follow dock keeps the user's settings. */
    void setSimulationOptions(const FollowSimulationOptions& options);
    const FollowSimulationOptions& simulationOptions() const { return m_simulationOptions; }
    /** @brief The camera profile of live sources and robot following (else the world's). */
    void setSourceCalibration(const DistanceCalibration& calibration);
    /** @brief The follow options of live sources and the robot: the panel's, with their profile. */
    FollowOptions sourceFollowOptions() const;
    /** @brief The Follow dock moved: the run follows with it from its next control period. */
    void applyFollow();
    /** @brief Thresholds and search settings for the run's next frame on. */
    void setDecisionOptions(const DecisionOptions& options);
    void setSearchOptions(const SearchOptions& options);

    /** @brief The simulated world follows the agent of identity @p id (a click on it). */
    void requestLeader(int id);

    /** @brief A frame was shown; the GUI thread spent @p guiMs on it. */
    void countFrame(double guiMs);
    LiveStats stats() const;
    /** @brief The status bar's line for @p frame: estimates, truth, rates, recording. */
    QString statusLine(const LiveFrame& frame) const;

Q_SIGNALS:
    /** A frame of the live run (never one a stopped run queued). */
    void frameReady(const tandem::LiveFrame& frame);
    /** The live run ended on its own (its end or an error), before the message saying so. */
    void ended();
    void statusMessage(const QString& message);

private:
    FollowPanel* m_followPanel;
    QWidget* m_window;
    LiveRun* m_run = nullptr;
    FollowSimulationOptions m_simulationOptions;
    std::optional<DistanceCalibration> m_sourceCalibration;
    std::vector<double> m_guiMs;
    int m_framesShown = 0;
    qint64 m_startedMs = 0;
};

} // namespace tandem
