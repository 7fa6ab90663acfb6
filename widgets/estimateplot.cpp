#include "estimateplot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QChart>
#include <QChartView>
#include <QGraphicsLayout>
#include <QImage>
#include <QLabel>
#include <QLineSeries>
#include <QList>
#include <QPainter>
#include <QScatterSeries>
#include <QTimer>
#include <QValueAxis>
#include <QVBoxLayout>

namespace tandem {

namespace {

/** The smallest span of the y axis, in the quantity's unit: noise-free runs stay readable. */
constexpr double kMinSpan = 20.0;

} // namespace

EstimatePlot::EstimatePlot(QWidget* parent)
    : TimePlot(parent)
{
    m_y->setLabelFormat(QStringLiteral("%.0f"));
    m_y->setTickType(QValueAxis::TicksDynamic);
    m_y->setTickAnchor(0);

    auto* raw = new QScatterSeries(m_chart);
    raw->setName(tr("raw"));
    const QColor red(220, 30, 30);
    raw->setMarkerSize(5);
    raw->setColor(red);
    raw->setBorderColor(red);
    // A light marker is painted per point; without it every point is a graphics item of its
    // own, made and destroyed at each replace().
    QImage dot(5, 5, QImage::Format_ARGB32_Premultiplied);
    dot.fill(Qt::transparent);
    {
        QPainter painter(&dot);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(Qt::NoPen);
        painter.setBrush(red);
        painter.drawEllipse(QRectF(0, 0, 5, 5));
    }
    raw->setLightMarker(dot);
    auto* median = new QLineSeries(m_chart);
    median->setName(tr("median + MaxChange"));
    median->setPen(QPen(QColor(245, 140, 0), 1.5));
    auto* ekf = new QLineSeries(m_chart);
    ekf->setName(tr("EKF"));
    ekf->setPen(QPen(QColor(30, 80, 230), 2.0));
    auto* truth = new QLineSeries(m_chart);
    truth->setName(tr("true"));
    truth->setPen(QPen(QColor(20, 20, 20), 1.5)); // a dashed pen costs a lot more to paint
    m_series = {raw, median, ekf, truth};
    // Drawn in this order: the truth at the bottom, the filters' lines over the measurements.
    for (QXYSeries* s : {static_cast<QXYSeries*>(truth), static_cast<QXYSeries*>(raw),
             static_cast<QXYSeries*>(median), static_cast<QXYSeries*>(ekf)}) {
        m_chart->addSeries(s);
        s->attachAxis(m_x);
        s->attachAxis(m_y);
    }

    m_readout = new QLabel(this);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    plotLayout()->addWidget(m_readout);
    setQuantity(tr("Value"), QString());
    setMinimumHeight(180);
    redraw(); // the empty window's axes, not Qt's 0 to 1
}

void EstimatePlot::setQuantity(const QString& name, const QString& unit)
{
    m_name = name;
    m_unit = unit;
    m_y->setTitleText(unit.isEmpty() ? name : tr("%1 (%2)").arg(name, unit));
    m_readout->setText(rmseText());
}

void EstimatePlot::addFrame(
    double tS, std::optional<double> raw, double median, double ekf, std::optional<double> truth)
{
    m_frames.push_back({tS, raw, median, ekf, truth});
    trim(m_frames);
}

void EstimatePlot::clearFrames()
{
    m_frames.clear();
}

void EstimatePlot::redraw()
{
    const double end = m_frames.empty() ? m_windowS : std::max(m_windowS, m_frames.back().tS);
    const double start = end - m_windowS;
    std::array<QList<QPointF>, kPaths> points;
    std::array<double, kPaths> squares{};
    std::array<int, kPaths> counts{};
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    bool scored = false;
    const auto add = [&](Path path, double tS, double value, const std::optional<double>& truth) {
        points[size_t(path)].append(QPointF(tS, value));
        lo = std::min(lo, value);
        hi = std::max(hi, value);
        // Scored like with like: every path at the frames with a detection, the only ones
        // at which raw has a value.
        if (truth && scored && path != Path::Truth) {
            const double e = value - *truth;
            squares[size_t(path)] += e * e;
            ++counts[size_t(path)];
        }
    };
    for (const Frame& f : m_frames) {
        if (f.tS < start) {
            continue;
        }
        scored = f.raw.has_value();
        if (f.raw) {
            add(Path::Raw, f.tS, *f.raw, f.truth);
        }
        add(Path::Median, f.tS, f.median, f.truth);
        add(Path::Ekf, f.tS, f.ekf, f.truth);
        if (f.truth) {
            add(Path::Truth, f.tS, *f.truth, f.truth);
        }
    }
    // One replace() per series: the chart redraws once per batch.
    for (int i = 0; i < kPaths; ++i) {
        m_series[size_t(i)]->replace(points[size_t(i)]);
        m_rmse[size_t(i)] = counts[size_t(i)] > 0
            ? std::optional<double>(std::sqrt(squares[size_t(i)] / counts[size_t(i)]))
            : std::nullopt;
    }
    const bool truthKnown = !points[size_t(Path::Truth)].isEmpty();
    m_truthKnown = truthKnown;
    if (series(Path::Truth)->isVisible() != truthKnown) {
        series(Path::Truth)->setVisible(truthKnown);
    }
    if (lo > hi) {
        lo = 0;
        hi = kMinSpan;
    }
    const double margin = std::max(0.08 * (hi - lo), 0.5 * std::max(0.0, kMinSpan - (hi - lo)));
    m_x->setRange(start, end);
    // Ticks at round values (1, 2 or 5 times a power of ten), about five of them;
    // QValueAxis::applyNiceNumbers() does the same at twice the cost of the whole redraw.
    const double raw = (hi - lo + 2 * margin) / 5;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = power
        * (raw <= power            ? 1
                : raw <= 2 * power ? 2
                : raw <= 5 * power ? 5
                                   : 10);
    if (m_y->tickInterval() != step) {
        m_y->setTickInterval(step);
    }
    m_y->setRange(std::floor((lo - margin) / step) * step, std::ceil((hi + margin) / step) * step);
    m_readout->setText(rmseText());
    m_dirty = false;
}

int EstimatePlot::shownPoints(Path path) const
{
    return int(series(path)->count());
}

QList<QPointF> EstimatePlot::shownValues(Path path) const
{
    return series(path)->points();
}

QPointF EstimatePlot::shownRange() const
{
    return QPointF(m_x->min(), m_x->max());
}

std::optional<double> EstimatePlot::rmse(Path path) const
{
    return m_rmse[size_t(path)];
}

QString EstimatePlot::rmseText() const
{
    const auto value = [this](Path path) {
        const std::optional<double> r = rmse(path);
        return r ? tr("%1 %2").arg(*r, 0, 'f', 1).arg(m_unit).trimmed() : tr("-");
    };
    if (!m_truthKnown) {
        return tr("RMSE against the truth (last %1 s): no truth known").arg(m_windowS, 0, 'f', 0);
    }
    return tr("RMSE at the detections (last %1 s): raw %2, median %3, EKF %4")
        .arg(m_windowS, 0, 'f', 0)
        .arg(value(Path::Raw), value(Path::Median), value(Path::Ekf));
}

} // namespace tandem
