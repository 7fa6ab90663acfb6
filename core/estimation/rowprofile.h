#pragma once

#include <vector>

namespace tandem {

/**
 * @brief Distance from the image row of the leader's window centre: ground-plane ranging.
 *
 * A camera at a fixed height and tilt over a flat floor sees a point of fixed height above
 * the floor lower in the image the nearer it is. For a pinhole camera and small angles the
 * distance is \f$d(y) = k / (y - y_0) + c\f$, with \f$y_0\f$ the row of that height's horizon
 * (cm, y in pixels downwards). Beyond the paper, which ranges by the window width alone: the
 * row errs independently of the width, so the distance filter gains from observing both.
 */
struct RowProfile
{
    double k = 0;  ///< cm px; 0: no profile
    double y0 = 0; ///< px
    double c = 0;  ///< cm

    bool valid() const { return k > 0; }
    /** @brief d(y) in cm; rows at or above the horizon give infinity. */
    double distanceCm(double rowPx) const;
    /** @brief The inverse y(d), px. */
    double rowPx(double distanceCm) const;
    /** @brief dy/dd at @p distanceCm, px per cm (negative): the EKF's Jacobian. */
    double rowSlope(double distanceCm) const;

    bool operator==(const RowProfile&) const = default;
};

/** @brief One calibration pair: the window centre's row and the distance it was seen at. */
struct RowSample
{
    double rowPx = 0;
    double distanceCm = 0;
};

/** @brief What calibrateRowProfile() found. */
struct RowCalibrationResult
{
    RowProfile profile;
    double rmsResidualCm = 0;
    double maxAbsResidualCm = 0;
    bool converged = false;
};

/**
 * @brief Least-squares fit of k, y0 and c to @p samples: for a given y0 the model is linear in
 *        k and c, so y0 is searched (golden section over the rows above every sample) with k
 *        and c solved exactly at each. Needs at least three samples at two rows or more.
 */
RowCalibrationResult calibrateRowProfile(const std::vector<RowSample>& samples);

} // namespace tandem
