#pragma once

namespace tandem {

/**
 * @brief The Wifibot's physical facts (BRIEF §5), in metres, seconds and encoder ticks.
 *
 * Robot frame: x forward, y to the robot's left, z up, origin on the ground below the centre.
 */
struct WifibotModel
{
    double trackM = 0.30;         ///< d: distance between the left and right wheel centres
    double halfWheelBaseM = 0.08; ///< a = b: front/rear axle distance from the centre
    double wheelRadiusM = 0.07;
    double wheelWidthM = 0.055;
    double chassisLengthM = 0.24;
    double chassisWidthM = 0.22;
    double chassisHeightM = 0.12;
    double chassisBottomM = 0.04; ///< ground clearance of the chassis box
    double ticksPerMetre = 5312.0;
    int maxSpeedTicks = 360; ///< command speed limit, ticks per 50 ms
    double controlPeriodS = 0.05;

    /** @brief Overall width seen from behind: track plus one wheel width (about 0.355 m). */
    double overallWidthM() const { return trackM + wheelWidthM; }
    /** @brief Speed in m/s of a command of @p ticksPer50ms. */
    double speedOfTicks(double ticksPer50ms) const
    {
        return ticksPer50ms / ticksPerMetre / controlPeriodS;
    }
    /** @brief Command ticks per 50 ms for a speed of @p metresPerSecond. */
    double ticksOfSpeed(double metresPerSecond) const
    {
        return metresPerSecond * ticksPerMetre * controlPeriodS;
    }
};

} // namespace tandem
