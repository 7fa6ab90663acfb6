#include "timeplot.h"

#include <algorithm>

#include <QTimer>
#include <QVBoxLayout>

#include "plotcanvas.h"

namespace tandem {

namespace {

constexpr int kRedrawMs = 200;

} // namespace

TimePlot::TimePlot(QWidget* parent)
    : QWidget(parent)
{
    m_canvas = new PlotCanvas(this);
    m_canvas->setXTitle(tr("Time (s)"));
    m_layout = new QVBoxLayout(this);
    m_layout->setContentsMargins(0, 0, 0, 0);
    m_layout->setSpacing(2);
    m_layout->addWidget(m_canvas, 1);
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

} // namespace tandem
