#include "install/datapaths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace tandem {

QString dataPath(const QString& relative)
{
    const QString binDir = QCoreApplication::instance() != nullptr
        ? QCoreApplication::applicationDirPath()
        : QFileInfo(QStringLiteral("/proc/self/exe")).canonicalPath();
    // TANDEM_DATA_FROM_BINDIR: share/tandem relative to bin, from GNUInstallDirs at configure time
    // (cmake/TandemInstallDirs.cmake), normally "../share/tandem".
    const QDir data(
        QDir::cleanPath(binDir + QLatin1Char('/') + QStringLiteral(TANDEM_DATA_FROM_BINDIR)));
    return relative.isEmpty() ? data.path() : QDir::cleanPath(data.filePath(relative));
}

} // namespace tandem
