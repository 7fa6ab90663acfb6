#pragma once

#include <deque>
#include <vector>

#include <QPointF>
#include <QStringList>
#include <QWidget>

class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QTimer;
class QValueAxis;

namespace tandem {

/**
 * @brief The paper's Fig. 9 live: each cascade's neighbour count over time, the min_neighbours
 *        line, and a marker on the frames where the selected cascade was a hit.
 *
 * Frames are buffered and the chart is redrawn in batches (every @c redrawMs, with
 * QXYSeries::replace(); Qt Charts' per-point append() costs O(N)), over a scrolling window of
 * the last @c windowS seconds. Paused, frames are still buffered but the chart stands still.
 */
class NeighbourPlot : public QWidget
{
    Q_OBJECT

public:
    explicit NeighbourPlot(QWidget* parent = nullptr);

    /** @brief One series per cascade, in bank order; clears the plot. */
    void setCascadeNames(const QStringList& names);
    /**
     * @brief One frame: the neighbour count of every cascade at time @p tS, the selected
     *        cascade and whether it was a hit.
     */
    void addFrame(double tS, const std::vector<int>& neighbours, int selected, bool hit);
    void setMinNeighbours(int minNeighbours);
    void setPaused(bool paused);
    bool isPaused() const { return m_paused; }
    void setWindowSeconds(double seconds);
    /** @brief Off: only redraw() (or a new min_neighbours) redraws, for an owner that batches. */
    void setAutoRedraw(bool enabled);
    void clear();

    /** @brief The points series @p i shows now (after the last redraw). */
    int shownPoints(int i) const;
    /** @brief The hit markers shown now. */
    int shownHits() const;
    /** @brief The y of the min_neighbours line shown now. */
    double shownMinNeighbours() const;

    /** @brief Redraws now instead of at the next batch. */
    void redraw();
    /** @brief Paints the chart now (QWidget::repaint() would leave the chart view's own
     *         viewport for later), for an owner that measures its paints. */
    void paintNow();

private:
    struct Frame
    {
        double tS;
        std::vector<int> neighbours;
        int selected;
        bool hit;
    };

    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    QValueAxis* m_x = nullptr;
    QValueAxis* m_y = nullptr;
    std::vector<QLineSeries*> m_series;
    QLineSeries* m_minLine = nullptr;
    QScatterSeries* m_hits = nullptr;
    QTimer* m_timer = nullptr;
    std::deque<Frame> m_frames;
    int m_minNeighbours = 3;
    double m_windowS = 20.0;
    bool m_paused = false;
    bool m_dirty = false;
};

} // namespace tandem
