#pragma once

#include <QStringList>

namespace tandem::cli {

/**
 * @brief `tandem-cli render`: writes a data set of simulated Wifibot renders.
 * @return the process exit code
 */
int runRender(const QStringList& arguments);

} // namespace tandem::cli
