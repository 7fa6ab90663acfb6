#include "training/lbpfeature.h"

namespace tandem {

std::vector<LbpFeature> generateLbpFeatures(cv::Size window)
{
    std::vector<LbpFeature> out;
    for (int w = 1; 3 * w <= window.width; ++w) {
        for (int h = 1; 3 * h <= window.height; ++h) {
            for (int y = 0; y + 3 * h <= window.height; ++y) {
                for (int x = 0; x + 3 * w <= window.width; ++x) {
                    out.push_back({cv::Rect(x, y, w, h)});
                }
            }
        }
    }
    return out;
}

} // namespace tandem
