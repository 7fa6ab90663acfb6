#pragma once

#include <cstdint>
#include <optional>

#include "robot/wifibotprotocol.h"

namespace tandem {

/** @brief The follower's wheels over one interval, as the EKFs take them (paper eqs. 8-11). */
struct WheelMotion
{
    double leftCmS = 0;  ///< N_L
    double rightCmS = 0; ///< N_R
    double intervalS = 0;
    /** @brief N̄enc = (N_L + N_R) / 2, the forward speed. */
    double mean() const { return 0.5 * (leftCmS + rightCmS); }
    /** @brief ΔN_enc = N_R - N_L, which turns the robot left when positive. */
    double difference() const { return rightCmS - leftCmS; }
};

/**
 * @brief Turns the cumulative odometry ticks of successive replies into wheel speeds.
 *
 * The counters are 32-bit and may wrap; the difference is taken modulo 2^32. Ticks per metre
 * are configurable (the Wifibot's about 5312).
 */
class OdometryTracker
{
public:
    explicit OdometryTracker(double ticksPerMetre = 5312.0);

    /**
     * @brief Adds a reply received at @p timeS seconds.
     * @return the motion since the previous reply; none for the first, or when no time passed
     */
    std::optional<WheelMotion> add(const wifibot::Reply& reply, double timeS);
    void reset() { m_last.reset(); }
    double ticksPerMetre() const { return m_ticksPerMetre; }

private:
    struct Sample
    {
        std::int32_t left;
        std::int32_t right;
        double timeS;
    };
    double m_ticksPerMetre;
    std::optional<Sample> m_last;
};

} // namespace tandem
