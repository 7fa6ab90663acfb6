#pragma once

#include <atomic>
#include <memory>
#include <optional>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "evaluation/datasetevaluation.h"
#include "training/cascadetrainer.h"
#include "training/trainingjob.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace tandem {

/**
 * @brief The Train Cascade dock: a cascade trained from an imglab dataset without leaving the
 *        window, then measured on a held-out part of it.
 *
 * The form names the dataset and which of its boxes (every box, a Wifibot role's view classes,
 * or the user's own labels), the window, the stages and samples, the feature type, the
 * negatives (the dataset's frames without boxes, image folders) and the share held out. Train
 * runs runTrainingJob() on a pool thread: each stage appears in the table as it ends (hit
 * rate, false alarm, negatives accepted, time), the bar shows the stages with the time left,
 * the log what happened. Cancel stops at once and keeps the checkpoint; Resume continues from
 * it. When training ends the cascade is evaluated on the held-out images (DatasetEvaluation,
 * the same figures as the Evaluation dock) and Load into Bank hands it to the window.
 */
class TrainCascadePanel : public QWidget
{
    Q_OBJECT

public:
    explicit TrainCascadePanel(QWidget* parent = nullptr);
    /** @brief Asks a running training to stop; it ends on its own (never waited for). */
    ~TrainCascadePanel() override;

    /** @brief The dataset to train from (the window's open one, or any file). */
    void setDataset(const QString& path);
    QString datasetPath() const;
    /** @brief The job the form describes (what Train runs). */
    TrainingJob job() const;
    /** @brief Starts training; false (with the reason in the log) when the form is incomplete. */
    bool train(bool resume = false);
    /** @brief Stops a running training at once; the checkpoint keeps the stages finished. */
    void cancel();
    bool isBusy() const { return m_busy; }
    /** @brief The last training's cascade file, empty before one finished. */
    const QString& trainedCascade() const { return m_trained; }
    /** @brief The held-out evaluation of the last cascade, if there was a held-out part. */
    const std::optional<DatasetScore>& heldOutScore() const { return m_heldOut; }

    QSpinBox* stagesSpin() const { return m_stages; }
    QSpinBox* positivesSpin() const { return m_positives; }
    QSpinBox* negativesSpin() const { return m_negatives; }
    QSpinBox* widthSpin() const { return m_width; }
    QSpinBox* heightSpin() const { return m_height; }
    QComboBox* boxesCombo() const { return m_boxes; }
    QLineEdit* labelsEdit() const { return m_labels; }
    QLineEdit* outputEdit() const { return m_output; }
    QListWidget* backgroundList() const { return m_backgrounds; }
    QCheckBox* datasetNegativesBox() const { return m_datasetNegatives; }
    QDoubleSpinBox* heldOutSpin() const { return m_heldOutShare; }
    QTableWidget* stageTable() const { return m_table; }
    QProgressBar* progressBar() const { return m_progress; }
    QPushButton* cancelButton() const { return m_cancelButton; }
    QPushButton* resumeButton() const { return m_resumeButton; }
    QPushButton* loadButton() const { return m_loadButton; }
    QLabel* resultLabel() const { return m_result; }

Q_SIGNALS:
    /** The user asked to load @p cascade into the window's bank. */
    void loadCascade(const QString& cascade);
    /** Training (and the held-out evaluation) ended: @p ok when a cascade was written. */
    void finished(bool ok);

private:
    struct Outcome;
    void chooseDataset();
    void chooseOutput();
    void addBackgroundFolder();
    void updateButtons();
    void stageDone(const StageReport& report);
    void done(const std::shared_ptr<Outcome>& outcome);
    void log(const QString& line);

    QLineEdit* m_dataset = nullptr;
    QComboBox* m_boxes = nullptr;
    QLineEdit* m_labels = nullptr;
    QSpinBox* m_width = nullptr;
    QSpinBox* m_height = nullptr;
    QSpinBox* m_stages = nullptr;
    QSpinBox* m_positives = nullptr;
    QSpinBox* m_negatives = nullptr;
    QComboBox* m_feature = nullptr;
    QCheckBox* m_datasetNegatives = nullptr;
    QListWidget* m_backgrounds = nullptr;
    QDoubleSpinBox* m_heldOutShare = nullptr;
    QLineEdit* m_output = nullptr;
    QPushButton* m_trainButton = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QPushButton* m_resumeButton = nullptr;
    QPushButton* m_loadButton = nullptr;
    QTableWidget* m_table = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_result = nullptr;
    QPlainTextEdit* m_log = nullptr;

    bool m_busy = false;
    int m_run = 0; ///< the running training's number; results of older ones are dropped
    std::shared_ptr<std::atomic<bool>> m_cancel;
    double m_stageTimeS = 0; ///< time of the stages trained in this run, for the time left
    int m_stagesTrained = 0; ///< stages trained (not resumed) in this run
    QString m_trained;
    std::optional<DatasetScore> m_heldOut;
};

} // namespace tandem
