#pragma once

#include <array>
#include <deque>
#include <optional>

#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>

#include "timeplot.h"

class QLabel;

namespace tandem {

/**
 * @brief The paper's Figs. 16-17 live for one quantity (distance or offset): the raw
 *        measurement, the median + MaxChange filter, the EKF and, when known, the truth, over
 *        time, with each estimate's RMSE against the truth over the frames in the window that
 *        have a detection (raw has a value only there, so all are scored on the same frames).
 *
 * Frames are buffered and the plot is redrawn in batches (every 200 ms, or by the owner with
 * redraw() after setAutoRedraw(false)) over a scrolling window of the last @c windowS seconds;
 * the canvas draws at most two points per pixel column of each series. Paused, frames are
 * still buffered but the plot and the RMSE read-out stand still.
 */
class EstimatePlot : public TimePlot
{
    Q_OBJECT

public:
    /** @brief The plot's series. */
    enum class Path
    {
        Raw,    ///< the period's measurement, points, only in periods that had one
        Median, ///< median + MaxChange
        Ekf,
        Truth ///< only where known
    };

    explicit EstimatePlot(QWidget* parent = nullptr);

    /** @brief The quantity's name and unit, e.g. "Distance" and "cm"; for the axis title and
     *         the read-out. */
    void setQuantity(const QString& name, const QString& unit);
    /**
     * @brief One frame at time @p tS (seconds, increasing).
     * @param raw the period's measurement, if it had one
     * @param truth the true value, if known
     */
    void addFrame(double tS, std::optional<double> raw, double median, double ekf,
        std::optional<double> truth);

    void redraw() override;

    /** @brief The points of @p path in the window shown now (after the last redraw), before
     *         the canvas decimates them to its width. */
    int shownPoints(Path path) const;
    /** @brief The points @p path shows now, (time s, value). */
    QList<QPointF> shownValues(Path path) const;
    /** @brief The time range the x axis shows now, seconds. */
    QPointF shownRange() const;
    /**
     * @brief Root mean square error of @p path against the truth over the frames of the window
     *        shown now that have both (Raw: only frames with a measurement); none without such
     *        frames or for Path::Truth.
     */
    std::optional<double> rmse(Path path) const;
    /** @brief The read-out under the chart. */
    QString rmseText() const;

protected:
    void clearFrames() override;

private:
    struct Frame
    {
        double tS;
        std::optional<double> raw;
        double median;
        double ekf;
        std::optional<double> truth;
    };

    static constexpr int kPaths = 4;

    int series(Path path) const { return m_series[size_t(path)]; }

    std::array<int, kPaths> m_series{}; ///< the canvas's series of each path
    QLabel* m_readout = nullptr;
    std::deque<Frame> m_frames;
    std::array<std::optional<double>, kPaths> m_rmse{};
    bool m_truthKnown = false;
    double m_givenUntilS = -1e300; ///< the last frame handed to the canvas
    double m_givenWindowS = 0;     ///< the window the canvas holds
    QString m_name;
    QString m_unit;
};

} // namespace tandem
