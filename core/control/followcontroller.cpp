#include "control/followcontroller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "detection/decision.h"
#include "detection/orientation.h"

namespace tandem {

QString measurementPathName(MeasurementPath path)
{
    switch (path) {
    case MeasurementPath::Raw:
        return QStringLiteral("raw");
    case MeasurementPath::Median:
        return QStringLiteral("median");
    case MeasurementPath::Ekf:
        break;
    }
    return QStringLiteral("ekf");
}

QStringList measurementPathNames()
{
    return {QStringLiteral("raw"), QStringLiteral("median"), QStringLiteral("ekf")};
}

bool measurementPathFromName(const QString& name, MeasurementPath* path)
{
    for (MeasurementPath p :
        {MeasurementPath::Raw, MeasurementPath::Median, MeasurementPath::Ekf}) {
        if (measurementPathName(p) == name) {
            *path = p;
            return true;
        }
    }
    return false;
}

std::optional<FollowMeasurement> measureDecision(const cv::Mat& image, const Decision& decision)
{
    if (!decision.hit || !decision.location) {
        return std::nullopt;
    }
    const cv::Rect& r = *decision.location;
    FollowMeasurement m;
    m.widthPx = r.width;
    m.offsetPx = r.x + r.width / 2.0 - image.cols / 2.0;
    m.viewClass = decision.viewClass;
    m.partial = decision.partial;
    m.centreRowPx = r.y + r.height / 2.0;
    const YawEstimate yaw = estimateYaw(image, r, decision.viewClass);
    if (yaw.valid) {
        m.yawDeg = yaw.yawDeg;
    }
    return m;
}

FollowMeasurement measureAgent(const cv::Mat& image, const AgentDetection& agent)
{
    Decision d;
    d.hit = true;
    d.location = agent.location;
    d.viewClass = agent.viewClass;
    d.partial = agent.partial;
    return *measureDecision(image, d);
}

RangedMeasurement rangeMeasurement(const DistanceCalibration& calibration,
    FollowMeasurement measurement, bool useRow, double maxRangeRatio)
{
    RangedMeasurement r;
    // One width scale for every view: the width under the every-view profile.
    measurement.widthPx = calibration.standardWidth(measurement.widthPx, measurement.viewClass);
    if (measurement.centreRowPx) {
        measurement.centreRowPx
            = calibration.standardRow(*measurement.centreRowPx, measurement.viewClass);
    }
    r.widthDistanceCm = calibration.profile.distanceCm(measurement.widthPx);
    if (calibration.row.valid() && measurement.centreRowPx) {
        const double d = calibration.row.distanceCm(*measurement.centreRowPx);
        if (std::isfinite(d)) {
            r.rowDistanceCm = d;
        }
    }
    if (useRow && r.rowDistanceCm && maxRangeRatio > 0) {
        const double ratio = r.widthDistanceCm / *r.rowDistanceCm;
        r.inconsistent = !(ratio <= maxRangeRatio && ratio * maxRangeRatio >= 1.0);
    }
    r.standard = measurement;
    return r;
}

EkfTuning FollowOptions::defaultTuning()
{
    EkfTuning t;
    t.q = Eigen::Vector2d(1.0, 10.0).asDiagonal();
    t.r = 200.0;
    t.gateSigma = 3.0;
    t.delaySteps = 5;
    return t;
}

EkfTuning FollowOptions::defaultOffsetTuning()
{
    EkfTuning t = defaultTuning();
    t.q = Eigen::Vector2d(1.0, 100.0).asDiagonal();
    t.r = 10.0;
    return t;
}

FollowController::FollowController(const FollowOptions& options)
    : m_options(options)
    , m_medianDistance(std::size_t(options.medianWindow))
    , m_medianOffset(std::size_t(options.medianWindow))
    , m_maxChangeDistance(options.maxChangeDistanceCm)
    , m_maxChangeOffset(options.maxChangeOffsetCm)
    , m_distanceEkf(options.calibration.profile, options.tuning)
    , m_offsetEkf(options.calibration.profile, options.offsetTuning, options.offsetRotationGain,
          options.calibration.robotWidthCm)
    , m_plainOffsetEkf(m_offsetEkf)
{
    if (options.useRow && options.calibration.row.valid()) {
        m_distanceEkf.setRowProfile(options.calibration.row, options.rowVariancePx2);
    }
}

void FollowController::reset()
{
    *this = FollowController(m_options);
}

void FollowController::observeHeading(double yawDeg, ViewClass viewClass)
{
    // How far off sin ψ is, by the class the yaw came with (measured on the simulated circle):
    // a side view fixes the heading to a few degrees, where sin ψ hardly changes; a front or
    // back view's yaw errs by 20° and more at the median, and sin ψ is near 0 with a slope of
    // 1 there, so those views tell nothing here.
    double sinError = 0;
    switch (viewClass) {
    case ViewClass::SideExtreme:
        sinError = 0.05;
        break;
    case ViewClass::Side:
        sinError = 0.3;
        break;
    default:
        return;
    }
    const FollowOptions& o = m_options;
    // The heading against the camera's axis: the yaw is against the line of sight, which is
    // the bearing atan(x / D) to the right of the axis. The leader then moves at
    // s (-sin φ, cos φ) sideways and away, at the time of the measurement.
    const double distance = m_distanceEkf.measurementTimeDistanceCm();
    const double sideways = m_offsetEkf.filter().measurementState()[0];
    const double phi = yawDeg * std::numbers::pi / 180.0 - std::atan2(sideways, distance);
    const double away = m_distanceEkf.filter().measurementState()[1];
    const double across = m_plainOffsetEkf.filter().measurementState()[1];
    const double speed = away * std::cos(phi) - across * std::sin(phi);
    const double alpha
        = std::clamp(o.tuning.periodS / std::max(o.leaderSpeedTimeS, 1e-6), 0.0, 1.0);
    m_leaderSpeed += alpha * (speed - m_leaderSpeed);
    const double spread = m_leaderSpeed * sinError;
    m_offsetEkf.observeVelocity(
        -m_leaderSpeed * std::sin(phi), o.headingVelocityVariance + spread * spread);
}

FollowStep FollowController::step(
    double leftCmS, double rightCmS, std::optional<FollowMeasurement> measurement)
{
    const FollowOptions& o = m_options;
    FollowStep s;
    if (measurement && !(measurement->widthPx > 0)) {
        measurement.reset();
    }
    if (measurement) {
        const RangedMeasurement r
            = rangeMeasurement(o.calibration, *measurement, o.useRow, o.maxRangeRatio);
        measurement = r.standard;
        s.rawDistanceCm = r.widthDistanceCm;
        s.rowDistanceCm = r.rowDistanceCm;
        s.rawOffsetCm
            = offsetCm(measurement->offsetPx, measurement->widthPx, o.calibration.robotWidthCm);
        s.inconsistent = r.inconsistent;
        const bool withRow = o.useRow && s.rowDistanceCm.has_value();
        // A window cut by the frame's edge neither: its width and row are not the leader's.
        s.partial = measurement->partial;
        // A window that disagrees with itself ranges for no path. The raw and median paths,
        // which have no gate of their own, drop it whole; the offset EKF still sees its offset
        // (and gates it), as it still shows on which side the leader is.
        if (s.ranges()) {
            // The row ranges more precisely than the width (see DistanceEkf::setRowProfile).
            const double range = withRow ? *s.rowDistanceCm : *s.rawDistanceCm;
            m_heldDistance = range;
            m_heldOffset = s.rawOffsetCm;
            m_medianDistanceValue = m_maxChangeDistance.filter(m_medianDistance.filter(range));
            m_medianOffsetValue = m_maxChangeOffset.filter(m_medianOffset.filter(*s.rawOffsetCm));
        }
    }
    m_periodsWithout = measurement ? 0 : m_periodsWithout + 1;
    // The EKFs run every period: they predict with the wheels and update when there is a
    // detection (which shows the scene tuning.delaySteps periods ago).
    const double mean = 0.5 * (leftCmS + rightCmS);
    const double difference = rightCmS - leftCmS;
    const bool ranged = measurement && s.ranges();
    m_distanceEkf.step(mean,
        ranged ? std::optional<double>(measurement->widthPx) : std::optional<double>(),
        ranged ? measurement->centreRowPx : std::optional<double>());
    if (m_distanceEkf.initialised()) {
        m_offsetEkf.step(difference, m_distanceEkf.distanceCm(),
            m_distanceEkf.measurementTimeDistanceCm(),
            measurement ? std::optional<double>(measurement->offsetPx) : std::optional<double>());
        // Always stepped, so that the heading can be switched on at any time.
        m_plainOffsetEkf.step(difference, m_distanceEkf.distanceCm(),
            m_distanceEkf.measurementTimeDistanceCm(),
            measurement ? std::optional<double>(measurement->offsetPx) : std::optional<double>());
        if (o.useHeading && measurement && measurement->yawDeg && m_offsetEkf.initialised()) {
            observeHeading(*measurement->yawDeg, measurement->viewClass);
        }
    }
    s.leaderSpeedCmS = m_leaderSpeed;
    s.medianDistanceCm = m_medianDistanceValue;
    s.medianOffsetCm = m_medianOffsetValue;
    s.ekfDistanceCm = m_distanceEkf.initialised() ? m_distanceEkf.distanceCm() : 0.0;
    s.ekfOffsetCm = m_offsetEkf.initialised() ? m_offsetEkf.offsetCm() : 0.0;

    s.tracking = m_heldDistance.has_value() && m_periodsWithout < o.lostAfterPeriods;
    if (!s.tracking) {
        return s; // stopped: no leader to follow
    }
    double distance = 0;
    double offset = 0;
    double leaderSpeed = 0;
    double leaderSideways = 0;
    switch (o.path) {
    case MeasurementPath::Raw:
        distance = *m_heldDistance;
        offset = *m_heldOffset;
        break;
    case MeasurementPath::Median:
        distance = m_medianDistanceValue;
        offset = m_medianOffsetValue;
        break;
    case MeasurementPath::Ekf:
        distance = s.ekfDistanceCm;
        offset = s.ekfOffsetCm;
        if (o.feedForward) {
            leaderSpeed = m_distanceEkf.velocityCmPerS();
            leaderSideways = m_offsetEkf.initialised() ? m_offsetEkf.velocityCmPerS() : 0.0;
        }
        break;
    }
    s.distanceErrorCm = distance - o.setPointCm;
    s.offsetErrorCm = offset;
    // Distance: forward speed on the error (plus the leader's own speed along the line of
    // sight). Bearing: the wheel-speed difference that turns the follower towards the leader.
    const double forward = std::clamp(
        o.distanceGain * s.distanceErrorCm + leaderSpeed, -o.maxForwardCmS, o.maxForwardCmS);
    const double bearing = std::max(distance, 1.0);
    const double turn = std::clamp(o.trackCm * (o.bearingGain * offset + leaderSideways) / bearing,
        -o.maxTurnCmS, o.maxTurnCmS);
    // A leader to the right (positive offset) needs a right turn: the left wheel faster.
    if (o.driving) {
        s.leftCmS = forward + 0.5 * turn;
        s.rightCmS = forward - 0.5 * turn;
    }
    return s;
}

} // namespace tandem
