#pragma once

#include <deque>
#include <vector>

#include <QPointF>
#include <QStringList>
#include <QWidget>

#include "timeplot.h"

namespace tandem {

/**
 * @brief The paper's Fig. 9 live: each cascade's neighbour count over time, the min_neighbours
 *        line, and a marker on the frames where the selected cascade was a hit.
 *
 * Frames are buffered and the plot is redrawn in batches (every 200 ms, or by the owner), over a
 * scrolling window of the last @c windowS seconds; the canvas draws at most two points per
 * pixel column of each series. Paused, frames are still buffered but the plot stands still.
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

    /** @brief The points of series @p i in the window shown now (after the last redraw),
     *         before the canvas decimates them to its width. */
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

    static constexpr int kMinLine = 0; ///< the canvas's series: the min_neighbours line,
    static constexpr int kHits = 1;    ///< the hits, then one per cascade
    static constexpr int kFirstCascade = 2;

    int m_cascades = 0;
    double m_givenUntilS = -1e300; ///< the last frame handed to the canvas
    double m_givenWindowS = 0;     ///< the window the canvas holds
    std::deque<Frame> m_frames;
    int m_minNeighbours = 3;
};

} // namespace tandem
