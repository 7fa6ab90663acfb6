#pragma once

#include <QStringList>

namespace tandem::cli {

/**
 * @brief `tandem-cli postures`: the paper's Fig. 15a table for a cascade bank on the simulated
 *        world (4 postures x 3 distances, 90 frames each).
 * @return the process exit code
 */
int runPostures(const QStringList& arguments);

} // namespace tandem::cli
