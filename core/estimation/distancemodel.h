#pragma once

#include <vector>

namespace tandem {

/**
 * @brief The distance model of the paper (eq. 7): the leader's distance from the width of its
 *        representative window, \f$d(w) = a_1 e^{-b_1 w} + a_2 e^{-b_2 w}\f$ (cm, w in pixels).
 *
 * The default is the paper's fit on the real robot and camera. A different camera (the
 * simulated one among them) needs its own fit: calibrateDistanceProfile().
 */
struct DistanceProfile
{
    double a1 = 50850.0;
    double b1 = 0.07287;
    double a2 = 311.2;
    double b2 = 0.005298;

    /** @brief d(w) in cm. */
    double distanceCm(double widthPx) const;
    /** @brief d'(w), cm per pixel (negative). */
    double slope(double widthPx) const;
    /**
     * @brief The inverse w(d): the window width, in pixels, of a leader @p distanceCm away.
     *
     * d(w) falls strictly for positive constants, so the inverse is unique; it is found by
     * bisection polished with Newton steps, within [0.5, 5000] px (clamped to those ends).
     */
    double widthPx(double distanceCm) const;
    /** @brief dw/dd at @p distanceCm, pixels per cm (negative): the EKF's Jacobian. */
    double widthSlope(double distanceCm) const;

    bool operator==(const DistanceProfile&) const = default;
};

/** @brief One calibration pair: a measured window width and the distance it was seen at. */
struct CalibrationSample
{
    double widthPx = 0;
    double distanceCm = 0;
};

/** @brief What calibrateDistanceProfile() found. */
struct CalibrationResult
{
    DistanceProfile profile;
    std::vector<double> residualsCm; ///< d(w_i) - d_i per sample
    double rmsResidualCm = 0;
    double maxAbsResidualCm = 0;
    int iterations = 0;
    bool converged = false;
};

/**
 * @brief Fits the four constants to @p samples by Levenberg-Marquardt (Marquardt's scaling of
 *        the normal equations' diagonal, analytic Jacobian), starting from @p initial.
 *
 * Needs at least 4 samples with positive widths and distances; with fewer, or when a step
 * would make a constant non-positive throughout, the result is not converged and keeps the
 * best profile reached.
 */
CalibrationResult calibrateDistanceProfile(
    const std::vector<CalibrationSample>& samples, const DistanceProfile& initial = {});

/**
 * @brief The paper's sideways model: an offset of @p offsetPx pixels of a leader whose window
 *        is @p widthPx wide is offsetPx * robotWidthCm / widthPx cm (the robot is ~37 cm wide).
 */
double offsetCm(double offsetPx, double widthPx, double robotWidthCm = 37.0);

} // namespace tandem
