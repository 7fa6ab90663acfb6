# Installing Tandem where Debian expects it (GNUInstallDirs: cmake/TandemInstallDirs.cmake) and
# packaging it as a .deb (CPack, `scripts/dev package`). The files the binaries read at run time
# are also staged in the build tree at the same place relative to the executables, so that a
# build-tree binary and an installed one find theirs alike (tandem::dataPath).
# The shipped files, by their path inside share/tandem.
file(GLOB shippedCascades CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/cascades/*.xml)
set(shippedFiles ${shippedCascades} cascades/sim-distance-profile.json sim-leader.png)
set(sourceOf_sim-leader.png docs/sim-leader.png)

# Staged beside the build tree's executables: build/release/app/ → build/release/share/tandem/.
# Each copy depends on its source, so an edited cascade reaches the next build's binaries.
get_target_property(appBinaryDir tandem-cli BINARY_DIR)
cmake_path(ABSOLUTE_PATH TANDEM_DATA_FROM_BINDIR BASE_DIRECTORY ${appBinaryDir} NORMALIZE
    OUTPUT_VARIABLE stagedDataDir)
set(stagedFiles)
foreach(file IN LISTS shippedFiles)
    if(DEFINED sourceOf_${file})
        set(source ${PROJECT_SOURCE_DIR}/${sourceOf_${file}})
    else()
        set(source ${PROJECT_SOURCE_DIR}/${file})
    endif()
    set(staged ${stagedDataDir}/${file})
    add_custom_command(OUTPUT ${staged}
        COMMAND ${CMAKE_COMMAND} -E copy ${source} ${staged}
        DEPENDS ${source}
        COMMENT "Staging share/tandem/${file}")
    list(APPEND stagedFiles ${staged})
    cmake_path(GET file PARENT_PATH subdir)
    install(FILES ${source} DESTINATION ${TANDEM_INSTALL_DATADIR}/${subdir})
endforeach()
add_custom_target(tandem_data ALL DEPENDS ${stagedFiles})
add_dependencies(tandem tandem_data)
add_dependencies(tandem-cli tandem_data)

install(TARGETS tandem tandem-cli
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    BUNDLE DESTINATION .)
# The translations need no file of their own: qt_add_translations embeds the .qm files in
# `tandem` as resources (:/i18n/tandem_hr.qm, :/i18n/tandem_fr.qm).
install(FILES unix/${TANDEM_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/tandem.png
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/128x128/apps
    RENAME ${TANDEM_APP_ID}.png)
install(FILES unix/${TANDEM_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

# The .deb: `scripts/dev package` → build/release/tandem_<version>_<arch>.deb. Its Depends are
# Debian's package names of the shared libraries the binaries link (dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tandem)
set(CPACK_PACKAGE_VENDOR Tandem)
set(CPACK_PACKAGE_CONTACT "Tandem Developer <dev@tandem.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "workbench for visual leader-follower tracking of mobile robots")
# One string, its lines as the control file shows them (CPack indents them).
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
    "A follower Wifibot finds a leader Wifibot in its camera image with five Haar"
    "cascades, turns the detection into distance and sideways offset, filters both"
    "with extended Kalman filters and drives to keep a set distance. Tandem validates"
    "cascades on still images, trains and evaluates them, tunes thresholds, annotates"
    "frames, compares filtered against raw measurements, teleoperates the robot and"
    "watches it follow, in a simulated world of its own when no robot is at hand."
    ""
    "The package holds the desktop application (tandem), the command-line tool"
    "(tandem-cli) and the five shipped Wifibot cascades.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Qt's own strings in Croatian and French; OpenCV's stock face cascades and sample photographs,
# which the app falls back to without the shipped cascades.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS qt6-translations-l10n)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "opencv-data, opencv-doc")
include(CPack)
