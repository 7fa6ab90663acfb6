#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "detection/detectorfactory.h"
#include "detection/searchoptions.h"
#include "evaluation/datasetevaluation.h"

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace tandem {

class PrCurvePlot;

/** @brief What an evaluation run detects with: the window's detector and settings. */
struct EvaluationSetup
{
    DetectorSpec detector; ///< the window's cascades or BoW model
    SearchOptions search;
    DecisionOptions decision;
};

/**
 * @brief The Evaluation dock: an imglab dataset against the window's detector, its TP/FP/FN/TN
 *        and precision, recall, F-measure following the thresholds live, the precision-recall
 *        curve over min_neighbours with the current point marked, and the frames in error.
 *
 * setDataset() runs a DatasetEvaluation on a pool thread (progress bar, Cancel), with the
 * cascades and search of the setup provider (the window's) and full search, or tracking when
 * "Track across images" is on. Afterwards setDecisionOptions() re-decides from the kept votes
 * with no new detection; with tracking on that replay is approximate (the search followed the
 * first run's decisions) and the dock says so. The PR curve is swept on a pool thread too
 * (curveReady()). Clicking a frame in error emits frameActivated().
 */
class EvaluationPanel : public QWidget
{
    Q_OBJECT

public:
    explicit EvaluationPanel(QWidget* parent = nullptr);
    /** @brief Asks a running evaluation to stop; its result is dropped. */
    ~EvaluationPanel() override;

    /** @brief Asked at the start of each run for the cascades, search and thresholds. */
    void setSetupProvider(std::function<EvaluationSetup()> provider);

    const QString& datasetPath() const { return m_datasetPath; }
    bool isBusy() const { return m_busy; }
    /** @brief The last finished evaluation, null before one. */
    const DatasetEvaluation* evaluation() const { return m_evaluation.get(); }
    /** @brief The score at the current thresholds (empty before an evaluation). */
    const DatasetScore& score() const { return m_score; }
    /** @brief Detection runs finished so far; a threshold change adds none. */
    int detectionRuns() const { return m_runs; }
    /** @brief Rows: the frames in error, in dataset order. */
    QTableWidget* errorList() const { return m_errors; }
    QTableWidget* cascadeTable() const { return m_cascades; }
    PrCurvePlot* prCurve() const { return m_curve; }
    QLabel* countsLabel() const { return m_counts; }
    QCheckBox* trackingBox() const { return m_tracking; }

public Q_SLOTS:
    /** @brief Evaluates the dataset at @p path (an evaluation still running is cancelled). */
    void setDataset(const QString& path);
    /** @brief New thresholds: re-decided from the kept votes, no new detection. */
    void setDecisionOptions(const DecisionOptions& options);
    /** @brief Evaluates the same dataset again (new cascades or search settings). */
    void rerun();
    void cancel();
    /** @brief Selects the next frame in error after the selected one and activates it. */
    void showNextError();

Q_SIGNALS:
    /** Emitted when a frame in error is clicked (or reached by Next Error). */
    void frameActivated(int imageIndex, const QString& imagePath);
    /** Emitted when a run has ended: @p ok false when it failed or was cancelled. */
    void finished(bool ok);
    /** Emitted when the PR curve has been drawn for the current min_percentage and history
     *  (it is swept on a pool thread after a run or a change of those). */
    void curveReady();

private:
    void start();
    void finish(std::shared_ptr<DatasetEvaluation> evaluation, const QString& error);
    void showScore();
    void activateRow(int row);

    std::function<EvaluationSetup()> m_provider;
    QString m_datasetPath;
    DecisionOptions m_decision;
    std::shared_ptr<DatasetEvaluation> m_evaluation;
    DatasetScore m_score;
    /** The sweep's other thresholds: it is made again only when these change. */
    std::optional<std::tuple<double, int, HistoryCount>> m_sweepKey;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    int m_run = 0;      ///< the current run's number; results of older runs are dropped
    int m_sweepRun = 0; ///< the same for the PR curve's sweeps
    int m_runs = 0;
    bool m_busy = false;

    QLabel* m_status = nullptr;
    QLabel* m_counts = nullptr;
    QLabel* m_note = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_rerun = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QPushButton* m_next = nullptr;
    QCheckBox* m_tracking = nullptr;
    QTableWidget* m_cascades = nullptr;
    QTableWidget* m_errors = nullptr;
    PrCurvePlot* m_curve = nullptr;
};

} // namespace tandem
