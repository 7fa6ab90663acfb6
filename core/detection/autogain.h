#pragma once

#include <opencv2/core/mat.hpp>

namespace tandem {

/**
 * @brief A dark 8-bit grey frame brightened by one gain for every pixel, as a camera's
 *        automatic gain would: the gain takes the frame's 99th-percentile grey level to 255,
 *        at most @p maxGain, and a frame that needs none (gain 1 or less) is returned as it is.
 *
 * Why (README, "Light and shadows"): the Haar cascades normalise each window by its standard
 * deviation, so a gain changes nothing for them but one rule, OpenCV's, that a window whose grey
 * levels vary by less than 10 (standard deviation) is flat and rejected at once. In dim light
 * the leader's windows fall under it. Unlike histogram equalisation the gain keeps the frame's
 * relative contrast: the noise and the bright walls are not stretched more than the leader.
 */
cv::Mat autoGained(const cv::Mat& grey, double maxGain = 4.0);

} // namespace tandem
