#pragma once

#include <QString>

namespace tandem {

/**
 * @brief Where Tandem's shipped, read-only files are: `share/tandem` beside the executable's
 * folder, as GNUInstallDirs lays out a prefix (`bin/tandem-cli` → `share/tandem/`).
 *
 * The build stages the same files at the same place relative to its executables
 * (`build/release/app/tandem-cli` → `build/release/share/tandem/`), so an installed copy and a
 * build-tree one find theirs alike and nothing of the source tree is compiled in. What lives
 * there: `cascades/` (the five Wifibot cascades and `sim-distance-profile.json`) and
 * `sim-leader.png` (a render of the simulated leader).
 *
 * The executable's folder is the kernel's (`/proc/self/exe`, through
 * QCoreApplication::applicationDirPath() once an application object exists): a symbolic link to
 * the binary finds the files of the prefix it links into. Nothing is checked for existence: the
 * caller's error names the path it did not find.
 *
 * @param relative A path inside `share/tandem`, e.g. `cascades` or `sim-leader.png`; empty for
 *        the folder itself.
 * @return The absolute, cleaned path.
 */
QString dataPath(const QString& relative = QString());

} // namespace tandem
