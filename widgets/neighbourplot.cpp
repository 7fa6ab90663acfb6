#include "neighbourplot.h"

#include <algorithm>
#include <cmath>

#include <QColor>
#include <QList>
#include <QPen>

#include "plotcanvas.h"
#include "plotmath.h"

namespace tandem {

namespace {

/** The cascades' colours, in bank order: those Qt Charts' light theme gave them before. */
const QColor kCascadeColours[] = {QColor(0xf6, 0xa6, 0x25), QColor(0x6d, 0x5f, 0xd5),
    QColor(0xbf, 0x59, 0x3e), QColor(0x20, 0x9f, 0xdf), QColor(0x99, 0xca, 0x53)};

} // namespace

NeighbourPlot::NeighbourPlot(QWidget* parent)
    : TimePlot(parent)
{
    m_canvas->setYTitle(tr("Neighbours"));
    m_canvas->addSeries(tr("min_neighbours"), PlotCanvas::Style::Level,
        QPen(QColor(90, 90, 90), 1.5, Qt::DashLine));
    m_canvas->addSeries(tr("hit"), PlotCanvas::Style::Dots, QPen(QColor(40, 90, 255), 4));
    setMinimumHeight(240);
}

void NeighbourPlot::setCascadeNames(const QStringList& names)
{
    m_canvas->removeSeriesFrom(kFirstCascade);
    for (int i = 0; i < int(names.size()); ++i) {
        m_canvas->addSeries(names[i], PlotCanvas::Style::Line,
            QPen(kCascadeColours[size_t(i) % std::size(kCascadeColours)], 2.0));
    }
    m_cascades = int(names.size());
    clear();
}

void NeighbourPlot::addFrame(double tS, const std::vector<int>& neighbours, int selected, bool hit)
{
    m_frames.push_back({tS, neighbours, selected, hit});
    trim(m_frames);
}

void NeighbourPlot::setMinNeighbours(int minNeighbours)
{
    m_minNeighbours = minNeighbours;
    m_dirty = true;
    if (!m_paused) {
        redraw();
    }
}

void NeighbourPlot::clearFrames()
{
    m_frames.clear();
    m_canvas->clearPoints();
    m_givenUntilS = -1e300;
}

void NeighbourPlot::redraw()
{
    const double end = m_frames.empty() ? m_windowS : std::max(m_windowS, m_frames.back().tS);
    const double start = end - m_windowS;
    if (m_givenWindowS != m_windowS) { // another window: the canvas takes it afresh
        m_canvas->clearPoints();
        m_givenUntilS = -1e300;
        m_givenWindowS = m_windowS;
    }
    // The frames the canvas does not have yet; the top over the whole window.
    std::vector<std::vector<QPointF>> fresh(static_cast<size_t>(m_cascades));
    std::vector<QPointF> hits;
    int top = m_minNeighbours + 1;
    for (const Frame& f : m_frames) {
        if (f.tS < start) {
            continue;
        }
        const bool isNew = f.tS > m_givenUntilS;
        for (size_t i = 0; i < fresh.size() && i < f.neighbours.size(); ++i) {
            if (isNew) {
                fresh[i].push_back(QPointF(f.tS, f.neighbours[i]));
            }
            top = std::max(top, f.neighbours[i]);
        }
        if (isNew && f.hit && f.selected >= 0 && size_t(f.selected) < f.neighbours.size()) {
            hits.push_back(QPointF(f.tS, f.neighbours[size_t(f.selected)]));
        }
    }
    for (size_t i = 0; i < fresh.size(); ++i) {
        m_canvas->appendPoints(kFirstCascade + int(i), fresh[i]);
    }
    m_canvas->appendPoints(kHits, hits);
    if (!m_frames.empty()) {
        m_givenUntilS = std::max(m_givenUntilS, m_frames.back().tS);
    }
    m_canvas->trimBefore(start);
    m_canvas->setLevel(kMinLine, m_minNeighbours);
    m_canvas->setXRange(start, end);
    // The top a whole tick: the axis (and the layer) change only when a tick is crossed.
    const double step = niceTickStep(top * 1.1, 5);
    m_canvas->setYRange(0, std::ceil(top * 1.1 / step) * step, step);
    m_dirty = false;
}

int NeighbourPlot::shownPoints(int i) const
{
    return i >= 0 && i < m_cascades ? int(m_canvas->points(kFirstCascade + i).size()) : 0;
}

int NeighbourPlot::shownHits() const
{
    return int(m_canvas->points(kHits).size());
}

double NeighbourPlot::shownMinNeighbours() const
{
    return m_canvas->level(kMinLine);
}

} // namespace tandem
