#include "plotmath.h"

#include <algorithm>
#include <cmath>

namespace tandem {

void decimateMinMax(
    std::span<const QPointF> points, double x0, double x1, int columns, std::vector<QPointF>& out)
{
    out.clear();
    if (columns < 1 || !(x1 > x0)) {
        return;
    }
    const double perX = columns / (x1 - x0);
    int column = -1;
    size_t lo = 0; // the current column's lowest and highest point, indices into points
    size_t hi = 0;
    const auto flush = [&] {
        if (column < 0) {
            return;
        }
        const size_t first = std::min(lo, hi);
        const size_t second = std::max(lo, hi);
        out.push_back(points[first]);
        if (second != first) {
            out.push_back(points[second]);
        }
    };
    for (size_t i = 0; i < points.size(); ++i) {
        const QPointF& p = points[i];
        if (!(p.x() >= x0 && p.x() <= x1)) {
            continue;
        }
        // The right edge belongs to the last column.
        const int c = std::min(columns - 1, int((p.x() - x0) * perX));
        if (c != column) {
            flush();
            column = c;
            lo = hi = i;
            continue;
        }
        if (p.y() < points[lo].y()) {
            lo = i;
        }
        if (p.y() > points[hi].y()) {
            hi = i;
        }
    }
    flush();
}

double niceTickStep(double span, int ticks)
{
    if (!(span > 0) || !std::isfinite(span) || ticks < 1) {
        return 1.0;
    }
    const double raw = span / ticks;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / power; // in [1, 10)
    return power * (m < 1.5 ? 1 : m < 3 ? 2 : m < 7 ? 5 : 10);
}

} // namespace tandem
