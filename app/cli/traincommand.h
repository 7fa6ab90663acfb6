#pragma once

#include <QStringList>

namespace tandem::cli {

/**
 * @brief `tandem-cli train`: trains a Haar cascade (OpenCV's traincascade, for OpenCV 4).
 * @return the process exit code
 */
int runTrain(const QStringList& arguments);

} // namespace tandem::cli
