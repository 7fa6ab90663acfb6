#pragma once

#include <QWidget>

#include "control/followcontroller.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace tandem {

/**
 * @brief Follow mode's controls: set point, the two gains, the measurement path (raw,
 *        median + MaxChange, EKF), whether the offset EKF uses the leader's heading,
 *        following on or off, and the live errors, command and leader speed.
 *
 * Every change is emitted at once as the whole FollowOptions (the ones given to
 * setOptions() with the panel's fields replaced).
 */
class FollowPanel : public QWidget
{
    Q_OBJECT

public:
    explicit FollowPanel(QWidget* parent = nullptr);

    /** @brief Shows @p options without emitting optionsChanged(). */
    void setOptions(const FollowOptions& options);
    FollowOptions options() const;
    /** @brief @p base with the panel's set point, gains, path, heading and driving. */
    FollowOptions applyTo(FollowOptions base) const;
    /** @brief A control period's errors and command, shown as they come. */
    void showStep(const FollowStep& step);
    /** @brief Clears the live read-outs (no run). */
    void clearStep();

    QDoubleSpinBox* setPointSpin() const { return m_setPoint; }
    QComboBox* pathCombo() const { return m_path; }
    QCheckBox* headingBox() const { return m_heading; }
    QPushButton* followButton() const { return m_follow; }
    const QString& errorsText() const;

Q_SIGNALS:
    void optionsChanged(const tandem::FollowOptions& options);

private:
    void emitChanged();
    void updateButton();

    FollowOptions m_options;
    QDoubleSpinBox* m_setPoint = nullptr;
    QDoubleSpinBox* m_distanceGain = nullptr;
    QDoubleSpinBox* m_bearingGain = nullptr;
    QComboBox* m_path = nullptr;
    QCheckBox* m_heading = nullptr;
    QPushButton* m_follow = nullptr;
    QLabel* m_errors = nullptr;
    QString m_errorsText;
    bool m_updating = false;
};

} // namespace tandem
