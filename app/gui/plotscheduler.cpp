#include "plotscheduler.h"

#include <optional>

#include "estimateplot.h"
#include "liverun.h"
#include "neighbourplot.h"

namespace tandem {

PlotScheduler::PlotScheduler(
    NeighbourPlot* neighbours, EstimatePlot* distance, EstimatePlot* offset, QObject* parent)
    : QObject(parent)
    , m_neighbours(neighbours)
    , m_distance(distance)
    , m_offset(offset)
{ }

void PlotScheduler::restart()
{
    m_distance->clear();
    m_offset->clear();
    m_redrawn.start();
}

void PlotScheduler::addFrame(const LiveFrame& frame)
{
    const FollowStep& f = frame.step;
    std::vector<int> neighbours;
    for (const CascadeDetection& c : frame.detection.cascades) {
        neighbours.push_back(c.neighbours);
    }
    m_neighbours->addFrame(
        frame.tS, neighbours, frame.detection.decision.selected, frame.detection.decision.hit);
    const auto known
        = [&frame](double v) { return frame.hasTruth ? std::optional<double>(v) : std::nullopt; };
    m_distance->addFrame(frame.tS, f.rawDistanceCm, f.medianDistanceCm, f.ekfDistanceCm,
        known(frame.trueDistanceCm));
    m_offset->addFrame(
        frame.tS, f.rawOffsetCm, f.medianOffsetCm, f.ekfOffsetCm, known(frame.trueOffsetCm));
}

void PlotScheduler::redrawDue()
{
    // Frames 200 ms or more apart (stills, a slow source): the whole batch at once.
    const bool slow = m_sinceLastFrame.isValid() && m_sinceLastFrame.elapsed() >= 200;
    m_sinceLastFrame.restart();
    if (m_neighbours->isPaused()) {
        m_due.clear(); // paused: not even the rest of a batch begun before
    } else if (m_due.empty() && m_redrawn.elapsed() >= 200) {
        m_due = {0, 1, 2};
        m_redrawn.restart();
    }
    bool drawn = false;
    while (!m_due.empty() && (!drawn || slow)) {
        const int which = m_due.front();
        m_due.erase(m_due.begin());
        if (which == 0) {
            if (m_neighbours->isVisible()) { // a hidden dock: nothing to draw
                m_neighbours->redraw();
                drawn = true;
            }
            continue;
        }
        EstimatePlot* p = which == 1 ? m_distance : m_offset;
        if (p->isVisible()) {
            p->redraw();
            drawn = true;
        }
    }
}

} // namespace tandem
