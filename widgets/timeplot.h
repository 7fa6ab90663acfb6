#pragma once

#include <deque>

#include <QWidget>

class QTimer;
class QVBoxLayout;

namespace tandem {

class PlotCanvas;

/**
 * @brief A plot over a scrolling time window, redrawn in batches: what NeighbourPlot and
 *        EstimatePlot share.
 *
 * Subclasses buffer frames and hand the window's points to their PlotCanvas in redraw(), one
 * PlotCanvas::setPoints() per series; the canvas decimates them to its width and paints. Every
 * 200 ms a changed plot is redrawn unless paused or setAutoRedraw(false), when only its owner
 * calls redraw().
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
    /** @brief The plot's canvas (series, axes), for tests and owners that inspect it. */
    const PlotCanvas* canvas() const { return m_canvas; }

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
    /** The layout holding the canvas; subclasses may add below it. */
    QVBoxLayout* plotLayout() const { return m_layout; }

    PlotCanvas* m_canvas = nullptr; ///< x: time, s
    double m_windowS = 20.0;
    bool m_paused = false;
    bool m_dirty = false;

private:
    QVBoxLayout* m_layout = nullptr;
    QTimer* m_timer = nullptr;
};

} // namespace tandem
