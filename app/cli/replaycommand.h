#pragma once

#include <QStringList>

namespace tandem::cli {

/** @brief `tandem-cli replay`: plays a recorded session back through the detector. */
int runReplay(const QStringList& arguments);

} // namespace tandem::cli
