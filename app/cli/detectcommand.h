#pragma once

#include <QStringList>

namespace tandem::cli {

/**
 * @brief `tandem-cli detect`: runs the cascade bank over an image, a folder, a video or a stream.
 * @param arguments the command line from the program name on, "detect" included
 * @return the process exit code
 */
int runDetect(const QStringList& arguments);

} // namespace tandem::cli
