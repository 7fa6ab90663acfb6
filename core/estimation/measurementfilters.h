#pragma once

#include <cstddef>
#include <deque>
#include <optional>

namespace tandem {

/**
 * @brief The median of the last n measurements (the paper's first clean-up before the EKF).
 *
 * Until n values have come, the median of those there are; an even count gives the mean of the
 * two middle values.
 */
class MedianFilter
{
public:
    explicit MedianFilter(std::size_t window = 5);

    /** @brief Adds @p value and returns the median of the window. */
    double filter(double value);
    void reset() { m_values.clear(); }
    std::size_t window() const { return m_window; }

private:
    std::size_t m_window;
    std::deque<double> m_values;
};

/**
 * @brief Limits the step between consecutive outputs to ±maxChange (the paper's second
 *        clean-up): a jump in the measurement is followed at that rate, a single outlier barely
 *        moves the output.
 */
class MaxChangeFilter
{
public:
    explicit MaxChangeFilter(double maxChange = 10.0);

    /** @brief The first value passes; later ones move at most maxChange from the last output. */
    double filter(double value);
    void reset() { m_last.reset(); }
    double maxChange() const { return m_maxChange; }

private:
    double m_maxChange;
    std::optional<double> m_last;
};

} // namespace tandem
