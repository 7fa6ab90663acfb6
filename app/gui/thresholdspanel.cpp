#include "thresholdspanel.h"

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSlider>
#include <QSpinBox>

namespace tandem {

ThresholdsPanel::ThresholdsPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* form = new QFormLayout(this);
    m_form = form;
    const DecisionOptions defaults;
    // A slider and a spin box that move together.
    const auto pair
        = [&](int lo, int hi, int value, const QString& tip, QSlider** slider, QSpinBox** spin) {
              auto* row = new QWidget(this);
              auto* layout = new QHBoxLayout(row);
              layout->setContentsMargins(0, 0, 0, 0);
              *slider = new QSlider(Qt::Horizontal, row);
              *spin = new QSpinBox(row);
              for (auto* w : {static_cast<QWidget*>(*slider), static_cast<QWidget*>(*spin)}) {
                  w->setToolTip(tip);
              }
              (*slider)->setRange(lo, hi);
              (*spin)->setRange(lo, hi);
              (*slider)->setValue(value);
              (*spin)->setValue(value);
              connect(*slider, &QSlider::valueChanged, *spin, &QSpinBox::setValue);
              connect(*spin, &QSpinBox::valueChanged, *slider, &QSlider::setValue);
              connect(*spin, &QSpinBox::valueChanged, this, &ThresholdsPanel::decisionChanged);
              layout->addWidget(*slider, 1);
              layout->addWidget(*spin);
              return row;
          };
    form->addRow(tr("Min neighbours"),
        pair(0, 200, defaults.minNeighbours,
            tr("A cascade detects when its neighbours are more than this"), &m_minNeighboursSlider,
            &m_minNeighboursSpin));
    form->addRow(tr("Min percentage"),
        pair(0, 100, int(defaults.minPercentage),
            tr("Share of the recent frames in which the cascade must have been the candidate"),
            &m_minPercentageSlider, &m_minPercentageSpin));
    m_historySpin = new QSpinBox(this);
    m_historySpin->setRange(1, 100);
    m_historySpin->setValue(defaults.historyLength);
    m_historySpin->setToolTip(tr("How many recent frames the percentage looks at"));
    connect(m_historySpin, &QSpinBox::valueChanged, this, &ThresholdsPanel::decisionChanged);
    form->addRow(tr("History (frames)"), m_historySpin);
    m_historyCountCombo = new QComboBox(this);
    m_historyCountCombo->addItem(tr("frames it detected in"), int(HistoryCount::Detected));
    m_historyCountCombo->addItem(tr("frames it was selected in"), int(HistoryCount::Selected));
    m_historyCountCombo->setCurrentIndex(m_historyCountCombo->findData(int(defaults.historyCount)));
    m_historyCountCombo->setToolTip(
        tr("Which of the recent frames count for the selected cascade's percentage: those in "
           "which it detected (more than min neighbours), or those in which it was selected"));
    connect(m_historyCountCombo, &QComboBox::currentIndexChanged, this,
        &ThresholdsPanel::decisionChanged);
    form->addRow(tr("History counts"), m_historyCountCombo);

    // How the cascades search: a new detection (live from the next frame, a still image at once).
    const SearchOptions search;
    const auto doublePair
        = [&](double lo, double hi, int decimals, double value, const QString& tip,
              QDoubleSpinBox** spin, QSlider** sliderOut = nullptr) {
              auto* row = new QWidget(this);
              auto* layout = new QHBoxLayout(row);
              layout->setContentsMargins(0, 0, 0, 0);
              auto* slider = new QSlider(Qt::Horizontal, row);
              *spin = new QDoubleSpinBox(row);
              if (sliderOut) {
                  *sliderOut = slider;
              }
              const double unit = std::pow(10.0, decimals);
              slider->setRange(int(std::lround(lo * unit)), int(std::lround(hi * unit)));
              (*spin)->setRange(lo, hi);
              (*spin)->setDecimals(decimals);
              (*spin)->setSingleStep(1.0 / unit);
              (*spin)->setValue(value);
              slider->setValue(int(std::lround(value * unit)));
              slider->setToolTip(tip);
              (*spin)->setToolTip(tip);
              QDoubleSpinBox* s = *spin;
              connect(slider, &QSlider::valueChanged, s, [s, unit](int v) {
                  if (std::lround(s->value() * unit) != v) {
                      s->setValue(v / unit);
                  }
              });
              connect(s, &QDoubleSpinBox::valueChanged, slider,
                  [slider, unit](double v) { slider->setValue(int(std::lround(v * unit))); });
              connect(s, &QDoubleSpinBox::valueChanged, this, &ThresholdsPanel::searchChanged);
              layout->addWidget(slider, 1);
              layout->addWidget(s);
              return row;
          };
    // As the paper gives it, the image shrinking by 0.95 per step: 1/0.95 is then the exact
    // default scale factor (a spin box of scale factors would round it).
    form->addRow(tr("Scale step"),
        doublePair(0.67, 0.99, 3, 1.0 / search.scaleFactor,
            tr("The image shrinks by this per scale step (the paper's 0.95; the scale factor is "
               "its inverse)"),
            &m_scaleStepSpin));
    m_minWidthSpin = new QSpinBox(this);
    m_minWidthSpin->setRange(0, 640);
    m_minWidthSpin->setSuffix(tr(" px"));
    m_minWidthSpin->setSpecialValueText(tr("cascade's window"));
    m_minWidthSpin->setToolTip(tr("Smallest window width searched"));
    connect(m_minWidthSpin, &QSpinBox::valueChanged, this, &ThresholdsPanel::searchChanged);
    form->addRow(tr("Min width"), m_minWidthSpin);
    form->addRow(tr("Tracking margin"),
        doublePair(0.0, 3.0, 2, search.trackingMargin,
            tr("Tracking searches the last window grown on each side by this many of its sizes"),
            &m_trackingMarginSpin));
    // The grey frame before the search: for dim light (README, Light and shadows). Both off as
    // in the paper.
    auto* greyRow = new QWidget(this);
    auto* greyLayout = new QHBoxLayout(greyRow);
    greyLayout->setContentsMargins(0, 0, 0, 0);
    m_autoGainCheck = new QCheckBox(tr("Auto gain"), greyRow);
    m_autoGainCheck->setChecked(search.autoGain);
    m_autoGainCheck->setToolTip(
        tr("Brighten a dark frame: one gain takes its 99th-percentile grey level to white, at "
           "most 4x (finds more leaders in dim light)"));
    m_equalizeCheck = new QCheckBox(tr("Equalise"), greyRow);
    m_equalizeCheck->setChecked(search.equalizeHistogram);
    m_equalizeCheck->setToolTip(tr("Equalise the grey frame's histogram before the search"));
    for (QCheckBox* check : {m_autoGainCheck, m_equalizeCheck}) {
        connect(check, &QCheckBox::toggled, this, &ThresholdsPanel::searchChanged);
        greyLayout->addWidget(check);
    }
    greyLayout->addStretch(1);
    form->addRow(tr("Grey frame"), greyRow);
    // A BoW detector's SVM threshold: a window is a candidate when its score exceeds it (a new
    // detection, as for the search settings). Shown only with a BoW model.
    m_scoreRow = doublePair(-5.0, 5.0, 2, 0.0,
        tr("A window is a candidate when its SVM score exceeds this (the model's own threshold "
           "at first)"),
        &m_scoreSpin, &m_scoreSlider);
    form->addRow(tr("SVM threshold"), m_scoreRow);
    form->setRowVisible(m_scoreRow, false);
}

void ThresholdsPanel::setScoreThresholdMode(std::optional<double> modelThreshold)
{
    const bool was = m_scoreOn;
    const double before = m_scoreSpin->value();
    m_scoreOn = modelThreshold.has_value();
    m_form->setRowVisible(m_scoreRow, m_scoreOn);
    m_scaleStepSpin->parentWidget()->setEnabled(!m_scoreOn); // the model's scales, not these
    m_scaleStepSpin->parentWidget()->setToolTip(
        m_scoreOn ? tr("A BoW model searches at its own scales") : QString());
    if (m_scoreOn) {
        m_scoreSpin->blockSignals(true); // one searchChanged below, not one per control
        m_scoreSpin->setValue(*modelThreshold);
        m_scoreSpin->blockSignals(false);
        m_scoreSlider->blockSignals(true);
        m_scoreSlider->setValue(int(std::lround(*modelThreshold * 100)));
        m_scoreSlider->blockSignals(false);
    }
    if (was != m_scoreOn || (m_scoreOn && before != m_scoreSpin->value())) {
        Q_EMIT searchChanged();
    }
}

DecisionOptions ThresholdsPanel::decisionOptions() const
{
    DecisionOptions o;
    o.minNeighbours = m_minNeighboursSpin->value();
    o.minPercentage = m_minPercentageSpin->value();
    o.historyLength = m_historySpin->value();
    o.historyCount = HistoryCount(m_historyCountCombo->currentData().toInt());
    return o;
}

SearchOptions ThresholdsPanel::searchOptions() const
{
    SearchOptions o;
    o.scaleFactor = 1.0 / m_scaleStepSpin->value();
    o.minSize = cv::Size(m_minWidthSpin->value(), 0);
    o.trackingMargin = m_trackingMarginSpin->value();
    o.autoGain = m_autoGainCheck->isChecked();
    o.equalizeHistogram = m_equalizeCheck->isChecked();
    if (m_scoreOn) {
        o.scoreThreshold = m_scoreSpin->value();
    }
    return o;
}

void ThresholdsPanel::setDecisionOptions(const DecisionOptions& options)
{
    m_minNeighboursSpin->setValue(options.minNeighbours);
    m_minPercentageSpin->setValue(int(options.minPercentage));
    m_historySpin->setValue(options.historyLength);
    m_historyCountCombo->setCurrentIndex(m_historyCountCombo->findData(int(options.historyCount)));
}

void ThresholdsPanel::setSearchOptions(const SearchOptions& options)
{
    m_scaleStepSpin->setValue(1.0 / options.scaleFactor);
    m_minWidthSpin->setValue(options.minSize.width);
    m_trackingMarginSpin->setValue(options.trackingMargin);
    m_autoGainCheck->setChecked(options.autoGain);
    m_equalizeCheck->setChecked(options.equalizeHistogram);
    if (m_scoreOn && options.scoreThreshold) {
        m_scoreSpin->setValue(*options.scoreThreshold);
    }
}

} // namespace tandem
