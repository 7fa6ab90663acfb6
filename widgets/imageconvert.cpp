#include "imageconvert.h"

#include <opencv2/imgproc.hpp>

namespace tandem {

QImage toQImage(const cv::Mat& image)
{
    if (image.empty() || image.depth() != CV_8U) {
        return {};
    }
    cv::Mat rgb;
    switch (image.channels()) {
    case 1:
        return QImage(
            image.data, image.cols, image.rows, int(image.step), QImage::Format_Grayscale8)
            .copy();
    case 3:
        cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
        return QImage(rgb.data, rgb.cols, rgb.rows, int(rgb.step), QImage::Format_RGB888).copy();
    case 4:
        cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGBA);
        return QImage(rgb.data, rgb.cols, rgb.rows, int(rgb.step), QImage::Format_RGBA8888).copy();
    default:
        return {};
    }
}

} // namespace tandem
