#pragma once

#include <span>
#include <vector>

#include <QPointF>

namespace tandem {

/**
 * @brief Reduces a series to what @p columns pixel columns can show: in each column its
 *        lowest and its highest point, in time order (one point when they are the same), the
 *        min/max decimation of plotting tools for long signals.
 *
 * A polyline through the result reaches every extreme of the series in every column, so a
 * spike of one sample stays visible however many samples share its column; it has at most
 * 2 × @p columns points whatever the series' length, so drawing it costs what the plot's width
 * allows, not what the series holds.
 * @param points the series, x increasing (points with x outside [x0, x1] are left out)
 * @param x0 the x at the left edge of column 0
 * @param x1 the x at the right edge of the last column (> x0)
 * @param columns the pixel columns (≥ 1)
 * @param out cleared, then the decimated points, x increasing
 */
void decimateMinMax(
    std::span<const QPointF> points, double x0, double x1, int columns, std::vector<QPointF>& out);

/**
 * @brief The round tick step (1, 2 or 5 times a power of ten) nearest to @p span / @p ticks.
 * @return the step; 1 for an empty or invalid span
 */
double niceTickStep(double span, int ticks);

} // namespace tandem
