# Where an install puts Tandem (Debian's layout, through GNUInstallDirs) and how the binaries find
# the shipped files at run time: share/tandem relative to the executable's folder. The relation
# is the same in an install prefix and in the build tree (dist/ stages the files there), so no
# path of the source or build tree is compiled in (core/install/datapaths.h).
include(GNUInstallDirs)
set(TANDEM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/tandem)
file(RELATIVE_PATH TANDEM_DATA_FROM_BINDIR
    ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/tandem)
# The desktop entry's, icon's and AppStream component's name (dist/unix/).
set(TANDEM_APP_ID invalid.tandem.Tandem)
