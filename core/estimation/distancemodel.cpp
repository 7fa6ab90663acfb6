#include "estimation/distancemodel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace tandem {

namespace {

constexpr double kMinWidthPx = 0.5;
constexpr double kMaxWidthPx = 5000.0;

} // namespace

double DistanceProfile::distanceCm(double w) const
{
    return a1 * std::exp(-b1 * w) + a2 * std::exp(-b2 * w);
}

double DistanceProfile::slope(double w) const
{
    return -a1 * b1 * std::exp(-b1 * w) - a2 * b2 * std::exp(-b2 * w);
}

double DistanceProfile::widthPx(double d) const
{
    double lo = kMinWidthPx;
    double hi = kMaxWidthPx;
    if (d >= distanceCm(lo)) {
        return lo;
    }
    if (d <= distanceCm(hi)) {
        return hi;
    }
    // Bisection to a pixel, then Newton to the last digit (d(w) is smooth and monotone).
    while (hi - lo > 1.0) {
        const double mid = 0.5 * (lo + hi);
        (distanceCm(mid) > d ? lo : hi) = mid;
    }
    double w = 0.5 * (lo + hi);
    for (int i = 0; i < 20; ++i) {
        const double s = slope(w);
        if (s == 0) {
            break;
        }
        const double next = std::clamp(w - (distanceCm(w) - d) / s, lo, hi);
        if (std::fabs(next - w) < 1e-12 * std::max(1.0, w)) {
            w = next;
            break;
        }
        w = next;
    }
    return w;
}

double DistanceProfile::widthSlope(double d) const
{
    const double s = slope(widthPx(d));
    return s != 0 ? 1.0 / s : 0.0;
}

CalibrationResult calibrateDistanceProfile(
    const std::vector<CalibrationSample>& samples, const DistanceProfile& initial)
{
    CalibrationResult result;
    result.profile = initial;
    std::vector<CalibrationSample> used;
    for (const CalibrationSample& s : samples) {
        if (s.widthPx > 0 && s.distanceCm > 0 && std::isfinite(s.widthPx)
            && std::isfinite(s.distanceCm)) {
            used.push_back(s);
        }
    }
    const auto n = Eigen::Index(used.size());
    const auto residuals = [&](const Eigen::Vector4d& p, Eigen::VectorXd& r) {
        const DistanceProfile f{p[0], p[1], p[2], p[3]};
        r.resize(n);
        for (Eigen::Index i = 0; i < n; ++i) {
            r[i] = f.distanceCm(used[size_t(i)].widthPx) - used[size_t(i)].distanceCm;
        }
        return r.squaredNorm();
    };
    Eigen::Vector4d p(initial.a1, initial.b1, initial.a2, initial.b2);
    Eigen::VectorXd r;
    double cost = residuals(p, r);
    if (n >= 4) {
        double lambda = 1e-3;
        Eigen::MatrixXd jacobian(n, 4);
        for (result.iterations = 0; result.iterations < 500; ++result.iterations) {
            for (Eigen::Index i = 0; i < n; ++i) {
                const double w = used[size_t(i)].widthPx;
                const double e1 = std::exp(-p[1] * w);
                const double e2 = std::exp(-p[3] * w);
                jacobian.row(i) << e1, -p[0] * w * e1, e2, -p[2] * w * e2;
            }
            const Eigen::Matrix4d jtj = jacobian.transpose() * jacobian;
            const Eigen::Vector4d g = jacobian.transpose() * r;
            bool improved = false;
            for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
                Eigen::Matrix4d a = jtj;
                a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-30);
                const Eigen::Vector4d step = a.ldlt().solve(-g);
                const Eigen::Vector4d trial = p + step;
                Eigen::VectorXd trialR;
                const double trialCost = (trial.array() > 0).all()
                    ? residuals(trial, trialR)
                    : std::numeric_limits<double>::infinity();
                if (trialCost < cost) {
                    const double gain = (cost - trialCost) / std::max(cost, 1e-300);
                    p = trial;
                    r = trialR;
                    cost = trialCost;
                    lambda = std::max(lambda / 10.0, 1e-12);
                    improved = true;
                    if (gain < 1e-12 || step.cwiseQuotient(p).cwiseAbs().maxCoeff() < 1e-10) {
                        result.converged = true;
                    }
                } else {
                    lambda *= 10.0;
                }
            }
            if (!improved) {
                // No step lowers the cost: a minimum, as far as doubles can tell.
                result.converged = lambda > 1e10;
                break;
            }
            if (result.converged) {
                break;
            }
        }
    }
    result.profile = DistanceProfile{p[0], p[1], p[2], p[3]};
    result.residualsCm.assign(r.data(), r.data() + r.size());
    result.rmsResidualCm = n ? std::sqrt(cost / double(n)) : 0.0;
    result.maxAbsResidualCm = n ? r.cwiseAbs().maxCoeff() : 0.0;
    return result;
}

double offsetCm(double offsetPx, double widthPx, double robotWidthCm)
{
    return widthPx > 0 ? offsetPx * robotWidthCm / widthPx : 0.0;
}

} // namespace tandem
