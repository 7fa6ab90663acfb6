#include "neighbourplot.h"

#include <algorithm>

#include <QChart>
#include <QChartView>
#include <QGraphicsLayout>
#include <QLineSeries>
#include <QList>
#include <QScatterSeries>
#include <QTimer>
#include <QValueAxis>
#include <QVBoxLayout>

namespace tandem {

namespace { } // namespace

NeighbourPlot::NeighbourPlot(QWidget* parent)
    : TimePlot(parent)
{
    m_y->setTitleText(tr("Neighbours"));
    m_y->setLabelFormat(QStringLiteral("%d"));
    m_minLine = new QLineSeries(m_chart);
    m_minLine->setName(tr("min_neighbours"));
    QPen dashed(QColor(90, 90, 90), 1.5, Qt::DashLine);
    m_minLine->setPen(dashed);
    m_hits = new QScatterSeries(m_chart);
    m_hits->setName(tr("hit"));
    m_hits->setMarkerSize(4);
    m_hits->setColor(QColor(40, 90, 255));
    m_hits->setBorderColor(QColor(40, 90, 255));
    for (auto* s : {static_cast<QXYSeries*>(m_minLine), static_cast<QXYSeries*>(m_hits)}) {
        m_chart->addSeries(s);
        s->attachAxis(m_x);
        s->attachAxis(m_y);
    }
    setMinimumHeight(240);
}

void NeighbourPlot::setCascadeNames(const QStringList& names)
{
    for (QLineSeries* s : m_series) {
        m_chart->removeSeries(s);
        delete s;
    }
    m_series.clear();
    for (const QString& name : names) {
        auto* s = new QLineSeries(m_chart);
        s->setName(name);
        m_chart->addSeries(s);
        s->attachAxis(m_x);
        s->attachAxis(m_y);
        m_series.push_back(s);
    }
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
}

void NeighbourPlot::redraw()
{
    const double end = m_frames.empty() ? m_windowS : std::max(m_windowS, m_frames.back().tS);
    const double start = end - m_windowS;
    std::vector<QList<QPointF>> points(m_series.size());
    QList<QPointF> hits;
    int top = m_minNeighbours + 1;
    for (const Frame& f : m_frames) {
        if (f.tS < start) {
            continue;
        }
        for (size_t i = 0; i < points.size() && i < f.neighbours.size(); ++i) {
            points[i].append(QPointF(f.tS, f.neighbours[i]));
            top = std::max(top, f.neighbours[i]);
        }
        if (f.hit && f.selected >= 0 && size_t(f.selected) < f.neighbours.size()) {
            hits.append(QPointF(f.tS, f.neighbours[size_t(f.selected)]));
        }
    }
    // One replace() per series: the chart redraws once per batch.
    for (size_t i = 0; i < m_series.size(); ++i) {
        m_series[i]->replace(points[i]);
    }
    m_hits->replace(hits);
    m_minLine->replace(
        QList<QPointF>{{start, double(m_minNeighbours)}, {end, double(m_minNeighbours)}});
    m_x->setRange(start, end);
    m_y->setRange(0, top * 1.1);
    m_dirty = false;
}

int NeighbourPlot::shownPoints(int i) const
{
    return i >= 0 && i < int(m_series.size()) ? int(m_series[size_t(i)]->count()) : 0;
}

int NeighbourPlot::shownHits() const
{
    return int(m_hits->count());
}

double NeighbourPlot::shownMinNeighbours() const
{
    return m_minLine->count() > 0 ? m_minLine->at(0).y() : 0.0;
}

} // namespace tandem
