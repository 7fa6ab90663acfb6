#pragma once

#include <QStringList>

namespace tandem::cli {

/** @brief `tandem-cli follow --sim`: the closed follow loop in the simulated world. */
int runFollow(const QStringList& arguments);

/** @brief `tandem-cli calibrate`: fits the distance profile from rendered frames. */
int runCalibrate(const QStringList& arguments);

} // namespace tandem::cli
