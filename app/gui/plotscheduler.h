#pragma once

#include <vector>

#include <QElapsedTimer>
#include <QObject>

namespace tandem {

class EstimatePlot;
class NeighbourPlot;
struct LiveFrame;

/**
 * @brief The live run's charts (the Neighbours dock, the Estimates dock's distance and
 *        offset): each frame's values in, the redraws in batches.
 *
 * The charts are redrawn in batches of about 200 ms, one chart a frame: at 15 fps the three
 * charts of a batch take three frames, and no frame pays for two. Frames 200 ms or more apart
 * (stills, a slow source) draw the whole batch at once; a hidden chart is not drawn, a paused
 * one not even for the rest of a batch begun before. A redraw only updates the plot's canvas:
 * the owner paints it with the rest of the window, inside the frame's measured GUI time.
 */
class PlotScheduler : public QObject
{
    Q_OBJECT

public:
    PlotScheduler(NeighbourPlot* neighbours, EstimatePlot* distance, EstimatePlot* offset,
        QObject* parent = nullptr);

    /** @brief A new live run: the estimates cleared, the first batch about 200 ms away. */
    void restart();
    /** @brief Adds @p frame's neighbours and estimates to the charts (not drawn yet). */
    void addFrame(const LiveFrame& frame);
    /** @brief Redraws the charts due now (painted at the window's next repaint). */
    void redrawDue();

private:
    NeighbourPlot* m_neighbours;
    EstimatePlot* m_distance;
    EstimatePlot* m_offset;
    QElapsedTimer m_redrawn;
    QElapsedTimer m_sinceLastFrame;
    std::vector<int> m_due; ///< charts of this batch still to draw: 0 neighbours, 1-2 estimates
};

} // namespace tandem
