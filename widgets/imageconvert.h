#pragma once

#include <opencv2/core/mat.hpp>

#include <QImage>

namespace tandem {

/** @brief A deep copy of an 8-bit BGR, BGRA or grey OpenCV image as a QImage. */
QImage toQImage(const cv::Mat& image);

} // namespace tandem
