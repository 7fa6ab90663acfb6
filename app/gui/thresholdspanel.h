#pragma once

#include <QWidget>

#include "detection/searchoptions.h"

class QDoubleSpinBox;
class QSlider;
class QSpinBox;

namespace tandem {

/**
 * @brief The Thresholds dock: the decision's thresholds (min neighbours, min percentage,
 *        history) and the cascades' search settings (scale step, min width, tracking margin).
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
    /** @brief The search settings set here (scale factor, min width, tracking margin; the rest
     *         the defaults). */
    SearchOptions searchOptions() const;
    /** @brief Sets the thresholds' controls one by one (each that moves emits decisionChanged). */
    void setDecisionOptions(const DecisionOptions& options);
    /** @brief Sets the search controls one by one (each that moves emits searchChanged). */
    void setSearchOptions(const SearchOptions& options);

    QSlider* minNeighboursSlider() const { return m_minNeighboursSlider; }
    QSlider* minPercentageSlider() const { return m_minPercentageSlider; }
    QSpinBox* minWidthSpin() const { return m_minWidthSpin; }
    /** @brief The scale step: the image's shrink per step, 1 / SearchOptions::scaleFactor. */
    QDoubleSpinBox* scaleStepSpin() const { return m_scaleStepSpin; }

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
    QDoubleSpinBox* m_scaleStepSpin = nullptr;
    QSpinBox* m_minWidthSpin = nullptr;
    QDoubleSpinBox* m_trackingMarginSpin = nullptr;
};

} // namespace tandem
