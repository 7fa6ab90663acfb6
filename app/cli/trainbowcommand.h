#pragma once

#include <QStringList>

namespace tandem::cli {

/**
 * @brief `tandem-cli train-bow`: trains a SIFT + Bag-of-Words + SVM detector (the NAO thesis)
 *        from an imglab dataset.
 * @return the process exit code
 */
int runTrainBow(const QStringList& arguments);

} // namespace tandem::cli
