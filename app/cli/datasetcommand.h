#pragma once

#include <QStringList>

namespace tandem::cli {

/**
 * @brief `tandem-cli dataset check|stats|convert|from-video|from-images`: imglab datasets
 *        checked, counted, converted to and from Pascal VOC and YOLO, made from a video or a
 *        folder of images.
 * @return the process exit code
 */
int runDataset(const QStringList& arguments);

} // namespace tandem::cli
