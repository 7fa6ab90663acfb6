#pragma once

#include <QStringList>

namespace tandem::cli {

/**
 * @brief `tandem-cli sim-serve`: the simulated follower on the network, Wifibot protocol on TCP
 *        and its camera as MJPEG over HTTP, until interrupted.
 * @return the process exit code
 */
int runSimServe(const QStringList& arguments);

} // namespace tandem::cli
