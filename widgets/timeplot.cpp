#include "timeplot.h"

#include <algorithm>

#include <QChart>
#include <QChartView>
#include <QGraphicsLayout>
#include <QTimer>
#include <QValueAxis>
#include <QVBoxLayout>

namespace tandem {

namespace {

constexpr int kRedrawMs = 200;

} // namespace

TimePlot::TimePlot(QWidget* parent)
    : QWidget(parent)
{
    m_chart = new QChart;
    m_chart->legend()->setAlignment(Qt::AlignRight);
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_chart->layout()->setContentsMargins(0, 0, 0, 0);
    m_x = new QValueAxis(m_chart);
    m_x->setTitleText(tr("Time (s)"));
    m_x->setLabelFormat(QStringLiteral("%.0f"));
    m_y = new QValueAxis(m_chart);
    m_chart->addAxis(m_x, Qt::AlignBottom);
    m_chart->addAxis(m_y, Qt::AlignLeft);
    m_view = new QChartView(m_chart, this);
    m_view->setRenderHint(QPainter::Antialiasing, false);
    m_layout = new QVBoxLayout(this);
    m_layout->setContentsMargins(0, 0, 0, 0);
    m_layout->setSpacing(2);
    m_layout->addWidget(m_view, 1);
    m_timer = new QTimer(this);
    m_timer->setInterval(kRedrawMs);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (m_dirty && !m_paused) {
            redraw();
        }
    });
    m_timer->start();
}

void TimePlot::setPaused(bool paused)
{
    m_paused = paused;
    if (!paused && m_dirty) {
        redraw();
    }
}

void TimePlot::setWindowSeconds(double seconds)
{
    m_windowS = std::max(1.0, seconds);
    m_dirty = true;
}

void TimePlot::setAutoRedraw(bool enabled)
{
    if (enabled) {
        m_timer->start();
    } else {
        m_timer->stop();
    }
}

void TimePlot::clear()
{
    clearFrames();
    m_dirty = true;
    redraw();
}

void TimePlot::paintNow()
{
    m_view->viewport()->repaint();
}

} // namespace tandem
