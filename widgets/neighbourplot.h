#pragma once

#include <deque>
#include <vector>

#include <QPointF>
#include <QStringList>
#include <QWidget>

#include "timeplot.h"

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
class NeighbourPlot : public TimePlot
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

    /** @brief The points series @p i shows now (after the last redraw). */
    int shownPoints(int i) const;
    /** @brief The hit markers shown now. */
    int shownHits() const;
    /** @brief The y of the min_neighbours line shown now. */
    double shownMinNeighbours() const;

    void redraw() override;

protected:
    void clearFrames() override;

private:
    struct Frame
    {
        double tS;
        std::vector<int> neighbours;
        int selected;
        bool hit;
    };

    std::vector<QLineSeries*> m_series;
    QLineSeries* m_minLine = nullptr;
    QScatterSeries* m_hits = nullptr;
    std::deque<Frame> m_frames;
    int m_minNeighbours = 3;
};

} // namespace tandem
