#pragma once

#include <QWidget>

#include "detection/searchoptions.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QSlider;
class QSpinBox;

namespace tandem {

/**
 * @brief The Thresholds dock: the decision's thresholds (min neighbours, min percentage,
 *        history and which of its frames count) and the search settings (scale step, min
 *        width, tracking margin, the grey frame's automatic gain and histogram equalisation);
 *        with a BoW detector the SVM threshold too, and the cascade-only scale step disabled.
 *
 * It only holds the values and says when they move; the window applies them (to the live run
 * from its next frame, to the still image at once).
 */
class ThresholdsPanel : public QWidget
{
    Q_OBJECT

public:
    explicit ThresholdsPanel(QWidget* parent = nullptr);

    /** @brief The thresholds the sliders set. */
    DecisionOptions decisionOptions() const;
    /** @brief The search settings set here (scale factor, min width, tracking margin, auto gain,
     *         equalisation, the SVM threshold with a BoW detector; the rest the defaults). */
    SearchOptions searchOptions() const;
    /** @brief Sets the thresholds' controls one by one (each that moves emits decisionChanged). */
    void setDecisionOptions(const DecisionOptions& options);
    /** @brief Sets the search controls one by one (each that moves emits searchChanged). */
    void setSearchOptions(const SearchOptions& options);
    /**
     * @brief A BoW detector: shows the SVM threshold at @p modelThreshold (the model's own) and
     *        disables the cascades' scale step; nullopt: cascades again (the row hidden).
     *        Emits searchChanged when the threshold in force changes.
     */
    void setScoreThresholdMode(std::optional<double> modelThreshold);
    bool hasScoreThreshold() const { return m_scoreOn; }

    QSlider* minNeighboursSlider() const { return m_minNeighboursSlider; }
    QSlider* minPercentageSlider() const { return m_minPercentageSlider; }
    QSpinBox* minWidthSpin() const { return m_minWidthSpin; }
    /** @brief Which recent frames count: index 0 detected, 1 selected (HistoryCount). */
    QComboBox* historyCountCombo() const { return m_historyCountCombo; }
    /** @brief The scale step: the image's shrink per step, 1 / SearchOptions::scaleFactor. */
    QDoubleSpinBox* scaleStepSpin() const { return m_scaleStepSpin; }
    /** @brief Brighten a dark frame first (SearchOptions::autoGain). */
    QCheckBox* autoGainCheck() const { return m_autoGainCheck; }
    /** @brief Equalise the grey frame's histogram (SearchOptions::equalizeHistogram). */
    QCheckBox* equalizeCheck() const { return m_equalizeCheck; }
    /** @brief The SVM threshold (BoW): a slider in hundredths and a spin box. */
    QSlider* scoreThresholdSlider() const { return m_scoreSlider; }
    QDoubleSpinBox* scoreThresholdSpin() const { return m_scoreSpin; }

Q_SIGNALS:
    /** Emitted when a threshold moved. */
    void decisionChanged();
    /** Emitted when a search setting moved. */
    void searchChanged();

private:
    QSlider* m_minNeighboursSlider = nullptr;
    QSpinBox* m_minNeighboursSpin = nullptr;
    QSlider* m_minPercentageSlider = nullptr;
    QSpinBox* m_minPercentageSpin = nullptr;
    QSpinBox* m_historySpin = nullptr;
    QComboBox* m_historyCountCombo = nullptr;
    QDoubleSpinBox* m_scaleStepSpin = nullptr;
    QSpinBox* m_minWidthSpin = nullptr;
    QDoubleSpinBox* m_trackingMarginSpin = nullptr;
    QCheckBox* m_autoGainCheck = nullptr;
    QCheckBox* m_equalizeCheck = nullptr;
    QFormLayout* m_form = nullptr;
    QWidget* m_scoreRow = nullptr;
    QSlider* m_scoreSlider = nullptr;
    QDoubleSpinBox* m_scoreSpin = nullptr;
    bool m_scoreOn = false;
};

} // namespace tandem
