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
        // B, G, R, 255 in memory is Format_RGB32 on a little-endian machine (0xffRRGGBB): the
        // raster engine's own format, drawn without a conversion at every paint.
        if constexpr (Q_BYTE_ORDER == Q_LITTLE_ENDIAN) {
            // Converted straight into the image's own pixels: one frame-sized buffer, no copy.
            QImage out(image.cols, image.rows, QImage::Format_RGB32);
            if (out.isNull()) {
                return {};
            }
            cv::Mat pixels(
                out.height(), out.width(), CV_8UC4, out.bits(), size_t(out.bytesPerLine()));
            cv::cvtColor(image, pixels, cv::COLOR_BGR2BGRA);
            return out;
        }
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
