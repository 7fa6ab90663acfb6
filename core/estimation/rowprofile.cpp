#include "estimation/rowprofile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem {

double RowProfile::distanceCm(double rowPx) const
{
    if (!(rowPx > y0)) {
        return std::numeric_limits<double>::infinity();
    }
    return k / (rowPx - y0) + c;
}

double RowProfile::rowPx(double distanceCm) const
{
    const double beyond = std::max(distanceCm - c, 1e-6);
    return y0 + k / beyond;
}

double RowProfile::rowSlope(double distanceCm) const
{
    const double beyond = std::max(distanceCm - c, 1e-6);
    return -k / (beyond * beyond);
}

namespace {

/** k and c by linear least squares for a fixed y0, and the sum of squared residuals. */
double solveLinear(const std::vector<RowSample>& s, double y0, double* k, double* c)
{
    // d = k u + c with u = 1 / (y - y0).
    double su = 0, sd = 0, suu = 0, sud = 0;
    for (const RowSample& p : s) {
        const double u = 1.0 / (p.rowPx - y0);
        su += u;
        sd += p.distanceCm;
        suu += u * u;
        sud += u * p.distanceCm;
    }
    const double n = double(s.size());
    const double det = n * suu - su * su;
    if (!(std::abs(det) > 0)) {
        return std::numeric_limits<double>::infinity();
    }
    *k = (n * sud - su * sd) / det;
    *c = (sd - *k * su) / n;
    double cost = 0;
    for (const RowSample& p : s) {
        const double e = *k / (p.rowPx - y0) + *c - p.distanceCm;
        cost += e * e;
    }
    return cost;
}

} // namespace

RowCalibrationResult calibrateRowProfile(const std::vector<RowSample>& samples)
{
    RowCalibrationResult result;
    std::vector<RowSample> used;
    double top = std::numeric_limits<double>::infinity();
    double bottom = -top;
    for (const RowSample& s : samples) {
        if (std::isfinite(s.rowPx) && std::isfinite(s.distanceCm) && s.distanceCm > 0) {
            used.push_back(s);
            top = std::min(top, s.rowPx);
            bottom = std::max(bottom, s.rowPx);
        }
    }
    if (used.size() < 3 || !(bottom > top)) {
        return result;
    }
    // The horizon lies above every sample: search y0 in [top - span * 50, top - span * 1e-3].
    const double span = bottom - top;
    double lo = top - 50.0 * span;
    double hi = top - 1e-3 * span;
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    double k = 0, c = 0;
    auto cost = [&](double y0) { return solveLinear(used, y0, &k, &c); };
    double a = hi - ratio * (hi - lo);
    double b = lo + ratio * (hi - lo);
    double fa = cost(a);
    double fb = cost(b);
    for (int i = 0; i < 200 && hi - lo > 1e-9 * span; ++i) {
        if (fa < fb) {
            hi = b;
            b = a;
            fb = fa;
            a = hi - ratio * (hi - lo);
            fa = cost(a);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + ratio * (hi - lo);
            fb = cost(b);
        }
    }
    const double y0 = fa < fb ? a : b;
    const double total = cost(y0);
    if (!std::isfinite(total) || !(k > 0)) {
        return result;
    }
    result.profile = {k, y0, c};
    double maxAbs = 0;
    for (const RowSample& s : used) {
        maxAbs = std::max(maxAbs, std::abs(result.profile.distanceCm(s.rowPx) - s.distanceCm));
    }
    result.rmsResidualCm = std::sqrt(total / double(used.size()));
    result.maxAbsResidualCm = maxAbs;
    result.converged = true;
    return result;
}

} // namespace tandem
