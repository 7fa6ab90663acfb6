#include "estimateplot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QLabel>
#include <QList>
#include <QPen>
#include <QVBoxLayout>

#include "plotcanvas.h"
#include "plotmath.h"

namespace tandem {

namespace {

/** The smallest span of the y axis, in the quantity's unit: noise-free runs stay readable. */
constexpr double kMinSpan = 20.0;

} // namespace

EstimatePlot::EstimatePlot(QWidget* parent)
    : TimePlot(parent)
{
    // Drawn in this order: the truth at the bottom, the filters' lines over the measurements.
    const int truth
        = m_canvas->addSeries(tr("true"), PlotCanvas::Style::Line, QPen(QColor(20, 20, 20), 1.5));
    const int raw
        = m_canvas->addSeries(tr("raw"), PlotCanvas::Style::Dots, QPen(QColor(220, 30, 30), 5));
    const int median = m_canvas->addSeries(
        tr("median + MaxChange"), PlotCanvas::Style::Line, QPen(QColor(245, 140, 0), 1.5));
    const int ekf
        = m_canvas->addSeries(tr("EKF"), PlotCanvas::Style::Line, QPen(QColor(30, 80, 230), 2.0));
    m_series = {raw, median, ekf, truth};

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
    m_canvas->setYTitle(unit.isEmpty() ? name : tr("%1 (%2)").arg(name, unit));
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
    m_canvas->clearPoints();
    m_givenUntilS = -1e300;
}

void EstimatePlot::redraw()
{
    const double end = m_frames.empty() ? m_windowS : std::max(m_windowS, m_frames.back().tS);
    const double start = end - m_windowS;
    if (m_givenWindowS != m_windowS) { // another window: the canvas takes it afresh
        m_canvas->clearPoints();
        m_givenUntilS = -1e300;
        m_givenWindowS = m_windowS;
    }
    std::array<std::vector<QPointF>, kPaths> fresh; // the frames the canvas does not have yet
    std::array<double, kPaths> squares{};
    std::array<int, kPaths> counts{};
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    bool scored = false;
    bool truthKnown = false;
    const auto add = [&](Path path, double tS, double value, const std::optional<double>& truth) {
        if (tS > m_givenUntilS) {
            fresh[size_t(path)].push_back(QPointF(tS, value));
        }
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
            truthKnown = true;
        }
    }
    for (int i = 0; i < kPaths; ++i) {
        m_canvas->appendPoints(m_series[size_t(i)], fresh[size_t(i)]);
        m_rmse[size_t(i)] = counts[size_t(i)] > 0
            ? std::optional<double>(std::sqrt(squares[size_t(i)] / counts[size_t(i)]))
            : std::nullopt;
    }
    if (!m_frames.empty()) {
        m_givenUntilS = std::max(m_givenUntilS, m_frames.back().tS);
    }
    m_canvas->trimBefore(start);
    m_truthKnown = truthKnown;
    m_canvas->setSeriesVisible(series(Path::Truth), truthKnown);
    if (lo > hi) {
        lo = 0;
        hi = kMinSpan;
    }
    const double margin = std::max(0.08 * (hi - lo), 0.5 * std::max(0.0, kMinSpan - (hi - lo)));
    m_canvas->setXRange(start, end);
    // Ticks at round values, about five of them, the range whole ticks.
    const double step = niceTickStep(hi - lo + 2 * margin, 5);
    m_canvas->setYRange(
        std::floor((lo - margin) / step) * step, std::ceil((hi + margin) / step) * step, step);
    m_readout->setText(rmseText());
    m_dirty = false;
}

int EstimatePlot::shownPoints(Path path) const
{
    return int(m_canvas->points(series(path)).size());
}

QList<QPointF> EstimatePlot::shownValues(Path path) const
{
    const std::span<const QPointF> points = m_canvas->points(series(path));
    return QList<QPointF>(points.begin(), points.end());
}

QPointF EstimatePlot::shownRange() const
{
    return m_canvas->xRange();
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
