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

} // namespace tandem
