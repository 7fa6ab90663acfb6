#pragma once

#include <QStringList>

namespace tandem::cli {

/**
 * @brief `tandem-cli evaluate`: a cascade's hit rate and false positives on rendered frames.
 * @return the process exit code
 */
int runEvaluate(const QStringList& arguments);

} // namespace tandem::cli
