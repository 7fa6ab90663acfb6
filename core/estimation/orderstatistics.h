#pragma once

#include <vector>

namespace tandem {

/**
 * @brief The @p q quantile of @p values, linearly interpolated between the closest ranks
 *        (Hyndman and Fan's type 7, what NumPy and R give by default).
 *
 * The sample quantile at position \f$h = (n - 1)\,q\f$ of the sorted values:
 * \f$x_{\lfloor h \rfloor} + (h - \lfloor h \rfloor)(x_{\lfloor h \rfloor + 1} -
 * x_{\lfloor h \rfloor})\f$. q = 0.5 is the median (the mean of the two middle values when n is
 * even), q = 0 the smallest value, q = 1 the largest.
 *
 * @param values taken by value: partially reordered in place, linear time
 * @param q in [0, 1] (clamped)
 * @return 0 when @p values is empty
 */
double quantile(std::vector<double> values, double q);

/** @brief quantile(values, 0.5). */
double median(std::vector<double> values);

} // namespace tandem
