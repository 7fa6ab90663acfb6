#pragma once

#include <cstdint>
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

/**
 * @brief Quantiles of a stream of values in fixed memory: a histogram of bins of one width
 *        over a fixed range, for runs whose length has no bound (a follow loop all afternoon).
 *
 * quantile() is that of the values rounded to their bins' centres (type 7, as quantile()), so
 * it is within half a bin of the exact one; values outside the range count in its end bins.
 */
class StreamingQuantile
{
public:
    /** @param binWidth > 0; the histogram holds (max - min) / binWidth + 1 bins */
    StreamingQuantile(double min, double max, double binWidth);

    void add(double value);
    std::int64_t count() const { return m_count; }
    /** @brief The @p q quantile (0 without values). */
    double quantile(double q) const;

private:
    double valueAtRank(std::int64_t rank) const;

    double m_min;
    double m_binWidth;
    std::vector<std::int64_t> m_bins;
    std::int64_t m_count = 0;
};

} // namespace tandem
