#include "detection/autogain.h"

#include <algorithm>
#include <array>

#include <opencv2/core.hpp>

namespace tandem {

cv::Mat autoGained(const cv::Mat& grey, double maxGain)
{
    CV_Assert(grey.type() == CV_8UC1);
    if (grey.empty()) {
        return grey;
    }
    std::array<long long, 256> histogram{};
    for (int y = 0; y < grey.rows; ++y) {
        const uchar* row = grey.ptr<uchar>(y);
        for (int x = 0; x < grey.cols; ++x) {
            ++histogram[row[x]];
        }
    }
    const long long total = grey.total();
    const long long below = total - total / 100; // the 99th percentile
    long long seen = 0;
    int level = 0;
    for (; level < 255; ++level) {
        seen += histogram[size_t(level)];
        if (seen >= below) {
            break;
        }
    }
    const double gain = std::min(maxGain, 255.0 / std::max(level, 1));
    if (gain <= 1.0) {
        return grey;
    }
    cv::Mat out;
    grey.convertTo(out, CV_8U, gain); // rounds and saturates
    return out;
}

} // namespace tandem
