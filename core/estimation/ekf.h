#pragma once

#include <deque>
#include <optional>
#include <utility>

#include <Eigen/Core>

#include "estimation/distancemodel.h"
#include "estimation/rowprofile.h"

namespace tandem {

/** @brief Tuning shared by the paper's two filters (defaults: the paper's P0, Q and R). */
struct EkfTuning
{
    Eigen::Matrix2d p0 = Eigen::Vector2d(10.0, 10.0).asDiagonal();
    Eigen::Matrix2d q = Eigen::Vector2d(0.01, 0.01).asDiagonal();
    double r = 10.0;       ///< measurement variance, px^2
    double periodS = 0.05; ///< T, the control period
    /** Innovation gate: a measurement further than this many standard deviations of the
     *  innovation is rejected (0: no gate). Beyond the paper. */
    double gateSigma = 0.0;
    /** After this many rejections in a row the filter starts again from the measurement (the
     *  leader really is elsewhere). */
    int maxRejections = 5;
    /** Camera delay in control periods: a measurement describes the scene this many steps ago,
     *  the estimate is carried forward over them with the logged inputs (0: none). */
    int delaySteps = 0;
};

/**
 * @brief A two-state [position, velocity] EKF with a constant-velocity model, an additive
 *        known input and a scalar measurement, carrying its estimate over a known delay.
 *
 * The state the measurements refer to is kept `delaySteps` periods in the past; the inputs of
 * the periods since are logged, and estimate() is that state predicted forward through them.
 * With delaySteps 0 it is the textbook EKF.
 */
class TwoStateEkf
{
public:
    explicit TwoStateEkf(const EkfTuning& tuning = {});

    /** @brief Forgets everything: uninitialised until the next initialise(). */
    void reset();
    bool initialised() const { return m_initialised; }
    /** @brief Starts the measurement-time state at (@p position, 0) with covariance P0. */
    void initialise(double position);

    /**
     * @brief One control period: logs @p inputIncrement (what the known input moves the
     *        position by this period) and advances the measurement-time state by the input
     *        logged delaySteps periods ago.
     */
    void advance(double inputIncrement);

    /**
     * @brief Measurement update of the measurement-time state: @p z observed, @p predicted the
     *        measurement function at that state, @p jacobian its derivative by the position.
     * @return false when the gate rejected it
     */
    bool update(double z, double predicted, double jacobian);
    /** @brief update() with its own measurement variance @p r (a second sensor). */
    bool update(double z, double predicted, double jacobian, double r);
    /**
     * @brief Measurement update of the measurement-time velocity by a direct observation
     *        @p z of it with variance @p r, gated like update(); a rejection here does not
     *        count towards a restart (it says nothing about where the target is).
     */
    bool updateVelocity(double z, double r);

    /** @brief The state the measurements refer to (delaySteps periods ago). */
    const Eigen::Vector2d& measurementState() const { return m_state; }
    const Eigen::Matrix2d& measurementCovariance() const { return m_p; }
    /** @brief The estimate now: the measurement-time state predicted over the delay. */
    Eigen::Vector2d estimate() const;
    Eigen::Matrix2d estimateCovariance() const;

    /** @brief The last update's innovation and its variance S. */
    double lastInnovation() const { return m_innovation; }
    double lastInnovationVariance() const { return m_innovationVariance; }
    int rejectedInARow() const { return m_rejected; }
    const EkfTuning& tuning() const { return m_tuning; }

private:
    void predict(Eigen::Vector2d& x, Eigen::Matrix2d& p, double inputIncrement) const;
    /** The Kalman update along @p h; false when the gate rejects @p innovation. */
    bool correct(const Eigen::RowVector2d& h, double innovation, double r);
    /** The measurement-time state and covariance predicted over the logged inputs. */
    std::pair<Eigen::Vector2d, Eigen::Matrix2d> carriedForward() const;

    EkfTuning m_tuning;
    bool m_initialised = false;
    Eigen::Vector2d m_state = Eigen::Vector2d::Zero();
    Eigen::Matrix2d m_p = Eigen::Matrix2d::Identity();
    std::deque<double> m_pending; ///< inputs of the periods since the measurement time
    double m_innovation = 0;
    double m_innovationVariance = 0;
    int m_rejected = 0;
};

/**
 * @brief The paper's distance filter (eq. 8-9): state [D, v_D] in cm and cm/s,
 *        D(k) = D(k-1) + T v_D(k-1) - g T N̄enc(k), observing the window width w(D) in pixels
 *        through the distance profile's inverse.
 *
 * N̄enc = (N_L + N_R) / 2 is the follower's mean wheel speed. Tandem feeds it in cm/s with
 * gain g = 1; the paper wrote g = 2 for its own encoder units. Configurable.
 */
class DistanceEkf
{
public:
    explicit DistanceEkf(
        const DistanceProfile& profile = {}, const EkfTuning& tuning = {}, double gain = 1.0);

    /**
     * @brief Also observes the window centre's row through @p row (ground-plane ranging, beyond
     *        the paper), with measurement variance @p rowVariancePx2, before the width.
     */
    void setRowProfile(const RowProfile& row, double rowVariancePx2);

    /**
     * @brief One control period. @p meanWheelSpeed is N̄enc; @p widthPx a detection's window
     *        width, or none when this period has none (then it only predicts); @p rowPx the
     *        window centre's row, used with a row profile.
     * @return whether a measurement was used
     */
    bool step(double meanWheelSpeed, std::optional<double> widthPx,
        std::optional<double> rowPx = std::nullopt);

    bool initialised() const { return m_ekf.initialised(); }
    double distanceCm() const { return m_ekf.estimate()[0]; }
    double velocityCmPerS() const { return m_ekf.estimate()[1]; }
    /** @brief The distance at the time of the measurements (delaySteps periods ago). */
    double measurementTimeDistanceCm() const { return m_ekf.measurementState()[0]; }
    const TwoStateEkf& filter() const { return m_ekf; }
    void reset() { m_ekf.reset(); }

private:
    DistanceProfile m_profile;
    RowProfile m_row;
    double m_rowVariance = 4.0;
    TwoStateEkf m_ekf;
    double m_gain;
};

/**
 * @brief The paper's sideways filter (eq. 10-11): state [x, v_x] in cm and cm/s,
 *        x(k) = x(k-1) + T v_x(k-1) + c D T ΔN_enc(k), observing the pixel offset
 *        x w(D) / robotWidth.
 *
 * ΔN_enc = N_R - N_L (cm/s); c = d / R² with R = sqrt((d/2)² + a²) in the paper's skid-steer
 * model (d the track, a the half wheel base); for an ideal differential drive c = 1/d.
 */
class OffsetEkf
{
public:
    /** @brief The paper's c = d / R² for a track @p trackCm and half wheel base @p halfBaseCm. */
    static double paperRotationGain(double trackCm = 30.0, double halfBaseCm = 8.0);

    explicit OffsetEkf(const DistanceProfile& profile = {}, const EkfTuning& tuning = {},
        double rotationGain = paperRotationGain(), double robotWidthCm = 37.0);

    /**
     * @brief One control period. @p distanceCm is the distance filter's estimate now,
     *        @p measurementDistanceCm its estimate at the measurement time; @p offsetPx the
     *        detection's horizontal offset from the image centre (positive right), if any.
     */
    bool step(double wheelSpeedDifference, double distanceCm, double measurementDistanceCm,
        std::optional<double> offsetPx);

    /**
     * @brief Observes the leader's sideways speed at the measurement time, @p cmS (positive to
     *        the right) with variance @p variance, e.g. from its heading (beyond the paper);
     *        nothing before the first offset.
     */
    bool observeVelocity(double cmS, double variance);

    bool initialised() const { return m_ekf.initialised(); }
    double offsetCm() const { return m_ekf.estimate()[0]; }
    double velocityCmPerS() const { return m_ekf.estimate()[1]; }
    const TwoStateEkf& filter() const { return m_ekf; }
    void reset() { m_ekf.reset(); }

private:
    DistanceProfile m_profile;
    TwoStateEkf m_ekf;
    double m_rotationGain;
    double m_robotWidthCm;
};

} // namespace tandem
