#include "estimation/measurementfilters.h"

#include <algorithm>
#include <vector>

namespace tandem {

MedianFilter::MedianFilter(std::size_t window)
    : m_window(std::max<std::size_t>(1, window))
{ }

double MedianFilter::filter(double value)
{
    m_values.push_back(value);
    while (m_values.size() > m_window) {
        m_values.pop_front();
    }
    std::vector<double> sorted(m_values.begin(), m_values.end());
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    return n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

MaxChangeFilter::MaxChangeFilter(double maxChange)
    : m_maxChange(maxChange)
{ }

double MaxChangeFilter::filter(double value)
{
    if (!m_last) {
        m_last = value;
    } else {
        *m_last += std::clamp(value - *m_last, -m_maxChange, m_maxChange);
    }
    return *m_last;
}

} // namespace tandem
