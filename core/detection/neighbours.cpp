#include "detection/neighbours.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <opencv2/core.hpp>

namespace tandem {

bool areNeighbours(const cv::Rect& a, const cv::Rect& b, double eps)
{
    const double delta = eps * (std::min(a.width, b.width) + std::min(a.height, b.height)) * 0.5;
    return std::abs(a.x - b.x) <= delta && std::abs(a.y - b.y) <= delta
        && std::abs(a.x + a.width - b.x - b.width) <= delta
        && std::abs(a.y + a.height - b.y - b.height) <= delta;
}

NeighbourGroup groupNeighbours(const std::vector<cv::Rect>& rawHits, double eps)
{
    NeighbourGroup group;
    if (rawHits.empty()) {
        return group;
    }
    const int classes = cv::partition(rawHits, group.labels,
        [eps](const cv::Rect& a, const cv::Rect& b) { return areNeighbours(a, b, eps); });

    // cv::partition numbers the classes in the order their first member appears, so the
    // first maximum found below is the tie-break documented in the header.
    std::vector<int> counts(classes, 0);
    std::vector<cv::Vec4i> sums(classes, cv::Vec4i::all(0));
    for (size_t i = 0; i < rawHits.size(); ++i) {
        const int label = group.labels[i];
        const cv::Rect& r = rawHits[i];
        ++counts[label];
        sums[label] += cv::Vec4i(r.x, r.y, r.width, r.height);
    }
    group.largestLabel = int(std::max_element(counts.begin(), counts.end()) - counts.begin());
    group.neighbours = counts[group.largestLabel];

    // Integer sums times a float reciprocal, rounded: the arithmetic of cv::groupRectangles.
    group.clusters.resize(size_t(classes));
    for (int label = 0; label < classes; ++label) {
        const cv::Vec4i& sum = sums[size_t(label)];
        const float s = 1.f / float(counts[size_t(label)]);
        group.clusters[size_t(label)] = {counts[size_t(label)],
            cv::Rect(cvRound(float(sum[0]) * s), cvRound(float(sum[1]) * s),
                cvRound(float(sum[2]) * s), cvRound(float(sum[3]) * s))};
    }
    group.representative = group.clusters[size_t(group.largestLabel)].representative;
    return group;
}

} // namespace tandem
