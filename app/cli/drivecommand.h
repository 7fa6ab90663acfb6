#pragma once

#include <QStringList>

namespace tandem::cli {

/** @brief `tandem-cli drive`: drives a Wifibot at given wheel speeds for a while, then stops. */
int runDrive(const QStringList& arguments);

} // namespace tandem::cli
