#include "followpanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>

namespace tandem {

FollowPanel::FollowPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* form = new QFormLayout(this);
    const auto spin = [this](double lo, double hi, double step, int decimals, const QString& suffix,
                          const QString& tip) {
        auto* s = new QDoubleSpinBox(this);
        s->setRange(lo, hi);
        s->setSingleStep(step);
        s->setDecimals(decimals);
        s->setSuffix(suffix);
        s->setToolTip(tip);
        s->setKeyboardTracking(false);
        connect(s, &QDoubleSpinBox::valueChanged, this, &FollowPanel::emitChanged);
        return s;
    };
    m_setPoint = spin(40, 400, 5, 0, tr(" cm"), tr("The distance the follower keeps"));
    m_distanceGain = spin(
        0, 10, 0.1, 2, tr(" /s"), tr("Forward speed per cm of distance error (cm/s per cm)"));
    m_bearingGain = spin(0, 20, 0.1, 2, tr(" /s"), tr("Turn rate per radian of bearing"));
    m_path = new QComboBox(this);
    m_path->addItem(tr("Raw"), measurementPathName(MeasurementPath::Raw));
    m_path->addItem(tr("Median + MaxChange"), measurementPathName(MeasurementPath::Median));
    m_path->addItem(tr("EKF"), measurementPathName(MeasurementPath::Ekf));
    m_path->setToolTip(tr("The measurement the controller acts on"));
    connect(m_path, &QComboBox::currentIndexChanged, this, &FollowPanel::emitChanged);
    m_heading = new QCheckBox(tr("Leader's heading (side views)"), this);
    m_heading->setToolTip(
        tr("The offset EKF also takes the leader's sideways speed from the yaw of side views "
           "and its estimated speed; off: the paper's filter"));
    connect(m_heading, &QCheckBox::toggled, this, &FollowPanel::emitChanged);
    m_follow = new QPushButton(this);
    m_follow->setCheckable(true);
    m_follow->setToolTip(tr("Off: the follower only estimates and stands still"));
    connect(m_follow, &QPushButton::toggled, this, [this] {
        updateButton();
        emitChanged();
    });
    m_errors = new QLabel(this);
    m_errors->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(tr("Set point"), m_setPoint);
    form->addRow(tr("Distance gain"), m_distanceGain);
    form->addRow(tr("Bearing gain"), m_bearingGain);
    form->addRow(tr("Filter"), m_path);
    form->addRow(m_heading);
    form->addRow(m_follow);
    form->addRow(m_errors);
    setOptions(m_options);
    clearStep();
}

void FollowPanel::setOptions(const FollowOptions& options)
{
    m_updating = true;
    m_options = options;
    m_setPoint->setValue(options.setPointCm);
    m_distanceGain->setValue(options.distanceGain);
    m_bearingGain->setValue(options.bearingGain);
    m_path->setCurrentIndex(m_path->findData(measurementPathName(options.path)));
    m_heading->setChecked(options.useHeading);
    m_follow->setChecked(options.driving);
    updateButton();
    m_updating = false;
}

FollowOptions FollowPanel::options() const
{
    return applyTo(m_options);
}

FollowOptions FollowPanel::applyTo(FollowOptions o) const
{
    o.setPointCm = m_setPoint->value();
    o.distanceGain = m_distanceGain->value();
    o.bearingGain = m_bearingGain->value();
    measurementPathFromName(m_path->currentData().toString(), &o.path);
    o.useHeading = m_heading->isChecked();
    o.driving = m_follow->isChecked();
    return o;
}

void FollowPanel::emitChanged()
{
    if (m_updating) {
        return;
    }
    m_options = options();
    Q_EMIT optionsChanged(m_options);
}

void FollowPanel::updateButton()
{
    m_follow->setText(
        m_follow->isChecked() ? tr("Following: click to stop") : tr("Stopped: click to follow"));
}

void FollowPanel::showStep(const FollowStep& step)
{
    QString text = step.tracking
        ? tr("Distance error %1 cm, offset %2 cm\nCommand left %3, right %4 cm/s")
              .arg(step.distanceErrorCm, 0, 'f', 1)
              .arg(step.offsetErrorCm, 0, 'f', 1)
              .arg(step.leftCmS, 0, 'f', 0)
              .arg(step.rightCmS, 0, 'f', 0)
        : tr("No leader in sight: standing still");
    if (step.tracking && m_heading->isChecked()) {
        text += QLatin1Char('\n') + tr("Leader speed %1 cm/s").arg(step.leaderSpeedCmS, 0, 'f', 0);
    }
    if (text != m_errorsText) {
        m_errorsText = text;
        m_errors->setText(text);
    }
}

void FollowPanel::clearStep()
{
    m_errorsText = tr("Not running");
    m_errors->setText(m_errorsText);
}

const QString& FollowPanel::errorsText() const
{
    return m_errorsText;
}

} // namespace tandem
