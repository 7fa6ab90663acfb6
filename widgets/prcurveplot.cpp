#include "prcurveplot.h"

#include <QChart>
#include <QChartView>
#include <QGraphicsLayout>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <QVBoxLayout>

namespace tandem {

PrCurvePlot::PrCurvePlot(QWidget* parent)
    : QWidget(parent)
{
    m_chart = new QChart;
    m_chart->legend()->setAlignment(Qt::AlignBottom);
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_chart->layout()->setContentsMargins(0, 0, 0, 0);
    m_recall = new QValueAxis(m_chart);
    m_recall->setTitleText(tr("Recall"));
    m_precision = new QValueAxis(m_chart);
    m_precision->setTitleText(tr("Precision"));
    for (QValueAxis* axis : {m_recall, m_precision}) {
        axis->setRange(0.0, 1.0);
        axis->setLabelFormat(QStringLiteral("%.1f"));
        axis->setTickCount(6);
    }
    m_chart->addAxis(m_recall, Qt::AlignBottom);
    m_chart->addAxis(m_precision, Qt::AlignLeft);
    m_curve = new QLineSeries(m_chart);
    m_curve->setName(tr("min_neighbours sweep"));
    m_curve->setPointsVisible(true);
    m_current = new QScatterSeries(m_chart);
    m_current->setName(tr("current thresholds"));
    m_current->setMarkerSize(12);
    m_current->setColor(QColor(220, 40, 40));
    m_current->setBorderColor(QColor(120, 0, 0));
    for (QXYSeries* s : {static_cast<QXYSeries*>(m_curve), static_cast<QXYSeries*>(m_current)}) {
        m_chart->addSeries(s);
        s->attachAxis(m_recall);
        s->attachAxis(m_precision);
    }
    m_view = new QChartView(m_chart, this);
    m_view->setRenderHint(QPainter::Antialiasing, true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);
    setMinimumSize(260, 220);
}

void PrCurvePlot::setSweep(const std::vector<SweepPoint>& sweep)
{
    QList<QPointF> points;
    points.reserve(qsizetype(sweep.size()));
    for (const SweepPoint& p : sweep) {
        points.append(QPointF(p.counts.recall(), p.counts.precision()));
    }
    m_curve->replace(points);
}

void PrCurvePlot::setCurrent(const DetectionCounts& counts)
{
    m_current->replace(QList<QPointF>{QPointF(counts.recall(), counts.precision())});
}

void PrCurvePlot::clear()
{
    m_curve->clear();
    m_current->clear();
}

QList<QPointF> PrCurvePlot::curvePoints() const
{
    return m_curve->points();
}

std::optional<QPointF> PrCurvePlot::currentPoint() const
{
    if (m_current->count() == 0) {
        return std::nullopt;
    }
    return m_current->at(0);
}

} // namespace tandem
