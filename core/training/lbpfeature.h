#pragma once

#include <vector>

#include <opencv2/core/types.hpp>

namespace tandem {

/**
 * @brief A multi-block LBP feature (Liao et al.; traincascade's LBP): a 3x3 grid of blocks of
 *        block.width x block.height from (block.x, block.y). Its value is an 8-bit code: each
 *        outer block's pixel sum compared (>=) with the centre block's, clockwise from the top
 *        left, giving bits 128 down to 1, exactly as OpenCV's LBPEvaluator computes it.
 */
struct LbpFeature
{
    cv::Rect block;
};

/** @brief Every LBP feature that fits a window of @p window: all positions, all block sizes. */
std::vector<LbpFeature> generateLbpFeatures(cv::Size window);

} // namespace tandem
