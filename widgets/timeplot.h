#pragma once

#include <deque>

#include <QWidget>

class QChart;
class QChartView;
class QTimer;
class QVBoxLayout;
class QValueAxis;

namespace tandem {

/**
 * @brief A chart over a scrolling time window, redrawn in batches: what NeighbourPlot and
 *        EstimatePlot share.
 *
 * Subclasses buffer frames and draw them in redraw() with one QXYSeries::replace() per series
 * (Qt Charts' per-point append() costs O(N)). Every 200 ms a changed plot is redrawn unless
 * paused or setAutoRedraw(false), when only its owner calls redraw().
 */
class TimePlot : public QWidget
{
    Q_OBJECT

public:
    explicit TimePlot(QWidget* parent = nullptr);

    void setPaused(bool paused);
    bool isPaused() const { return m_paused; }
    void setWindowSeconds(double seconds);
    double windowSeconds() const { return m_windowS; }
    /** @brief Off: only redraw() redraws, for an owner that batches. */
    void setAutoRedraw(bool enabled);
    /** @brief Drops every frame and redraws. */
    void clear();
    /** @brief Redraws now instead of at the next batch. */
    virtual void redraw() = 0;
    /** @brief Paints the chart now (QWidget::repaint() would leave the chart view's own
     *         viewport for later), for an owner that measures its paints. */
    void paintNow();

protected:
    /** Drops the buffered frames (clear()). */
    virtual void clearFrames() = 0;
    /** Keeps a little more than the window of @p frames (each with a `tS`), so that a longer
     *  window can be chosen later, and marks the plot changed. */
    template <typename Frame> void trim(std::deque<Frame>& frames)
    {
        while (!frames.empty() && frames.front().tS < frames.back().tS - 2 * m_windowS) {
            frames.pop_front();
        }
        m_dirty = true;
    }
    /** The layout holding the chart view; subclasses may add below it. */
    QVBoxLayout* plotLayout() const { return m_layout; }

    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    QValueAxis* m_x = nullptr; ///< time, s
    QValueAxis* m_y = nullptr;
    double m_windowS = 20.0;
    bool m_paused = false;
    bool m_dirty = false;

private:
    QVBoxLayout* m_layout = nullptr;
    QTimer* m_timer = nullptr;
};

} // namespace tandem
