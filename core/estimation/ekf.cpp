#include "estimation/ekf.h"

#include <cmath>

#include <Eigen/Dense>

namespace tandem {

TwoStateEkf::TwoStateEkf(const EkfTuning& tuning)
    : m_tuning(tuning)
{ }

void TwoStateEkf::reset()
{
    m_initialised = false;
    m_pending.clear();
    m_rejected = 0;
}

void TwoStateEkf::initialise(double position)
{
    m_state = Eigen::Vector2d(position, 0.0);
    m_p = m_tuning.p0;
    m_initialised = true;
    m_rejected = 0;
}

void TwoStateEkf::predict(Eigen::Vector2d& x, Eigen::Matrix2d& p, double inputIncrement) const
{
    const double t = m_tuning.periodS;
    Eigen::Matrix2d f;
    f << 1.0, t, 0.0, 1.0;
    x = f * x + Eigen::Vector2d(inputIncrement, 0.0);
    p = f * p * f.transpose() + m_tuning.q;
}

void TwoStateEkf::advance(double inputIncrement)
{
    m_pending.push_back(inputIncrement);
    while (int(m_pending.size()) > std::max(0, m_tuning.delaySteps)) {
        if (m_initialised) {
            predict(m_state, m_p, m_pending.front());
        }
        m_pending.pop_front();
    }
}

bool TwoStateEkf::update(double z, double predicted, double jacobian)
{
    return update(z, predicted, jacobian, m_tuning.r);
}

bool TwoStateEkf::update(double z, double predicted, double jacobian, double r)
{
    if (correct(Eigen::RowVector2d(jacobian, 0.0), z - predicted, r)) {
        m_rejected = 0;
        return true;
    }
    ++m_rejected;
    return false;
}

bool TwoStateEkf::updateVelocity(double z, double r)
{
    return correct(Eigen::RowVector2d(0.0, 1.0), z - m_state[1], r);
}

bool TwoStateEkf::correct(const Eigen::RowVector2d& h, double innovation, double r)
{
    const double s = (h * m_p * h.transpose())(0, 0) + r;
    m_innovation = innovation;
    m_innovationVariance = s;
    if (m_tuning.gateSigma > 0
        && innovation * innovation > m_tuning.gateSigma * m_tuning.gateSigma * s) {
        return false;
    }
    const Eigen::Vector2d k = m_p * h.transpose() / s;
    m_state += k * innovation;
    m_p = (Eigen::Matrix2d::Identity() - k * h) * m_p;
    return true;
}

std::pair<Eigen::Vector2d, Eigen::Matrix2d> TwoStateEkf::carriedForward() const
{
    Eigen::Vector2d x = m_state;
    Eigen::Matrix2d p = m_p;
    for (double u : m_pending) {
        predict(x, p, u);
    }
    return {x, p};
}

Eigen::Vector2d TwoStateEkf::estimate() const
{
    return carriedForward().first;
}

Eigen::Matrix2d TwoStateEkf::estimateCovariance() const
{
    return carriedForward().second;
}

DistanceEkf::DistanceEkf(const DistanceProfile& profile, const EkfTuning& tuning, double gain)
    : m_profile(profile)
    , m_ekf(tuning)
    , m_gain(gain)
{ }

void DistanceEkf::setRowProfile(const RowProfile& row, double rowVariancePx2)
{
    m_row = row;
    m_rowVariance = rowVariancePx2;
}

bool DistanceEkf::step(
    double meanWheelSpeed, std::optional<double> widthPx, std::optional<double> rowPx)
{
    const double t = m_ekf.tuning().periodS;
    m_ekf.advance(-m_gain * t * meanWheelSpeed);
    if (!widthPx || !(*widthPx > 0)) {
        return false;
    }
    const bool withRow = m_row.valid() && rowPx && std::isfinite(m_row.distanceCm(*rowPx));
    // A start (or restart) takes the row's range when there is one.
    const double first = withRow ? m_row.distanceCm(*rowPx) : m_profile.distanceCm(*widthPx);
    if (!m_ekf.initialised()) {
        m_ekf.initialise(first);
        return true;
    }
    // The row first when there is one: it ranges more precisely than the width and, unlike
    // the width, does not depend on the view, so a width the view distorts is then judged
    // (and gated) against a state the row has already corrected. Rejections in a row count
    // both sensors'.
    bool used = false;
    if (withRow) {
        const double d = m_ekf.measurementState()[0];
        used = m_ekf.update(*rowPx, m_row.rowPx(d), m_row.rowSlope(d), m_rowVariance);
    }
    const double d = m_ekf.measurementState()[0];
    used = m_ekf.update(*widthPx, m_profile.widthPx(d), m_profile.widthSlope(d)) || used;
    if (used) {
        return true;
    }
    if (m_ekf.rejectedInARow() > m_ekf.tuning().maxRejections) {
        m_ekf.initialise(first);
        return true;
    }
    return false;
}

double OffsetEkf::paperRotationGain(double trackCm, double halfBaseCm)
{
    const double r2 = trackCm * trackCm / 4.0 + halfBaseCm * halfBaseCm;
    return trackCm / r2;
}

OffsetEkf::OffsetEkf(const DistanceProfile& profile, const EkfTuning& tuning, double rotationGain,
    double robotWidthCm)
    : m_profile(profile)
    , m_ekf(tuning)
    , m_rotationGain(rotationGain)
    , m_robotWidthCm(robotWidthCm)
{ }

bool OffsetEkf::step(double wheelSpeedDifference, double distanceCm, double measurementDistanceCm,
    std::optional<double> offsetPx)
{
    const double t = m_ekf.tuning().periodS;
    m_ekf.advance(m_rotationGain * distanceCm * t * wheelSpeedDifference);
    if (!offsetPx || !std::isfinite(*offsetPx) || !(measurementDistanceCm > 0)) {
        return false;
    }
    // Pixels per cm sideways at the leader's distance.
    const double scale = m_profile.widthPx(measurementDistanceCm) / m_robotWidthCm;
    if (!m_ekf.initialised()) {
        m_ekf.initialise(*offsetPx / scale);
        return true;
    }
    if (m_ekf.update(*offsetPx, m_ekf.measurementState()[0] * scale, scale)) {
        return true;
    }
    if (m_ekf.rejectedInARow() > m_ekf.tuning().maxRejections) {
        m_ekf.initialise(*offsetPx / scale);
        return true;
    }
    return false;
}

bool OffsetEkf::observeVelocity(double cmS, double variance)
{
    return m_ekf.initialised() && std::isfinite(cmS) && m_ekf.updateVelocity(cmS, variance);
}

} // namespace tandem
