#include "estimation/orderstatistics.h"

#include <algorithm>
#include <cmath>

namespace tandem {

double quantile(std::vector<double> values, double q)
{
    if (values.empty()) {
        return 0.0;
    }
    const double h = std::clamp(q, 0.0, 1.0) * double(values.size() - 1);
    const auto below = size_t(std::floor(h));
    const auto at = values.begin() + std::ptrdiff_t(below);
    std::nth_element(values.begin(), at, values.end());
    const double low = *at;
    if (below + 1 >= values.size()) {
        return low;
    }
    // The next rank is the smallest value above the nth element's partition.
    const double high = *std::min_element(at + 1, values.end());
    return low + (h - double(below)) * (high - low);
}

double median(std::vector<double> values)
{
    return quantile(std::move(values), 0.5);
}

StreamingQuantile::StreamingQuantile(double min, double max, double binWidth)
    : m_min(min)
    , m_binWidth(binWidth)
    , m_bins(size_t(std::max(0.0, std::ceil((max - min) / binWidth))) + 1, 0)
{ }

void StreamingQuantile::add(double value)
{
    if (std::isnan(value)) {
        return;
    }
    const double bin = std::round((value - m_min) / m_binWidth);
    ++m_bins[size_t(std::clamp(bin, 0.0, double(m_bins.size() - 1)))];
    ++m_count;
}

double StreamingQuantile::valueAtRank(std::int64_t rank) const
{
    std::int64_t seen = 0;
    for (size_t i = 0; i < m_bins.size(); ++i) {
        seen += m_bins[i];
        if (seen > rank) {
            return m_min + double(i) * m_binWidth;
        }
    }
    return m_min + double(m_bins.size() - 1) * m_binWidth;
}

double StreamingQuantile::quantile(double q) const
{
    if (m_count == 0) {
        return 0.0;
    }
    // As quantile(): between the ranks around (n - 1) q.
    const double h = std::clamp(q, 0.0, 1.0) * double(m_count - 1);
    const auto below = std::int64_t(std::floor(h));
    const double low = valueAtRank(below);
    if (below + 1 >= m_count) {
        return low;
    }
    return low + (h - double(below)) * (valueAtRank(below + 1) - low);
}

} // namespace tandem
