# test_install: `cmake --install` into a temporary prefix outside the checkout, then the
# installed binaries run from a folder outside it too. The installed tandem-cli must find the
# shipped cascades in <prefix>/share/tandem (its detect output with no cascade option is the
# Wifibot cascades' own), must stop naming that folder once it is gone, the installed tandem must
# open on the simulated world, no installed binary may hold a path of the source or build tree,
# and the desktop entry and AppStream file must validate.
#
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DBUILD_CLI=... -DIMAGE=... -DAPP_ID=...
#       -DBINDIR=bin -DDATADIR=share -DDESKTOP_FILE_VALIDATE=... -DAPPSTREAMCLI=... -P checkinstall.cmake
cmake_minimum_required(VERSION 3.25)

if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
    set(tmpRoot "$ENV{TMPDIR}")
else()
    set(tmpRoot /tmp)
endif()
string(RANDOM LENGTH 10 ALPHABET abcdefghijklmnopqrstuvwxyz0123456789 token)
set(work "${tmpRoot}/tandem-install-check-${token}")
set(prefix "${work}/prefix")
set(elsewhere "${work}/elsewhere")
file(MAKE_DIRECTORY "${elsewhere}")

function(fail message)
    file(REMOVE_RECURSE "${work}")
    message(FATAL_ERROR "test_install: ${message}")
endfunction()

cmake_path(IS_PREFIX SOURCE_DIR "${work}" NORMALIZE workInSource)
if(workInSource)
    fail("the temporary folder ${work} is inside the checkout ${SOURCE_DIR}")
endif()
foreach(built IN ITEMS "${BUILD_CLI}")
    if(NOT EXISTS "${built}")
        fail("${built} is not built; build the project before running the tests")
    endif()
endforeach()

execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --strip
    RESULT_VARIABLE rc OUTPUT_VARIABLE installLog ERROR_VARIABLE installLog)
if(NOT rc EQUAL 0)
    fail("cmake --install ${BUILD_DIR} --prefix ${prefix} failed (${rc}):\n${installLog}")
endif()

set(data "${prefix}/${DATADIR}/tandem")
foreach(installed IN ITEMS
        "${BINDIR}/tandem" "${BINDIR}/tandem-cli"
        "${DATADIR}/tandem/cascades/wifi_all.xml" "${DATADIR}/tandem/cascades/wifi_front_back.xml"
        "${DATADIR}/tandem/cascades/wifi_side.xml" "${DATADIR}/tandem/cascades/wifi_fb_extreme.xml"
        "${DATADIR}/tandem/cascades/wifi_side_extreme.xml"
        "${DATADIR}/tandem/cascades/sim-distance-profile.json" "${DATADIR}/tandem/sim-leader.png"
        "${DATADIR}/applications/${APP_ID}.desktop"
        "${DATADIR}/icons/hicolor/128x128/apps/${APP_ID}.png"
        "${DATADIR}/metainfo/${APP_ID}.metainfo.xml")
    if(NOT EXISTS "${prefix}/${installed}")
        fail("${prefix}/${installed} was not installed")
    endif()
endforeach()

# No path of the checkout (or of a build tree outside it) in what was installed.
string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" sourcePattern "${SOURCE_DIR}")
string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" buildPattern "${BUILD_DIR}")
foreach(binary IN ITEMS tandem tandem-cli)
    file(STRINGS "${prefix}/${BINDIR}/${binary}" leaks REGEX "${sourcePattern}|${buildPattern}")
    if(leaks)
        list(GET leaks 0 leak)
        fail("${prefix}/${BINDIR}/${binary} holds a path of the source or build tree: ${leak}")
    endif()
endforeach()

# The installed tandem-cli, from outside the checkout, with no cascade option: the shipped
# cascades, so the same rows as the build's tandem-cli given the checkout's cascades.
file(COPY "${IMAGE}" DESTINATION "${elsewhere}")
cmake_path(GET IMAGE FILENAME imageName)
execute_process(COMMAND "${prefix}/${BINDIR}/tandem-cli" detect "${imageName}"
    WORKING_DIRECTORY "${elsewhere}" RESULT_VARIABLE rc OUTPUT_VARIABLE installedRows
    ERROR_VARIABLE installedErr TIMEOUT 120)
if(NOT rc EQUAL 0)
    fail("installed tandem-cli detect ${imageName} exited ${rc}: ${installedErr}")
endif()
execute_process(COMMAND "${BUILD_CLI}" detect --cascades-dir "${SOURCE_DIR}/cascades"
    "${imageName}"
    WORKING_DIRECTORY "${elsewhere}" RESULT_VARIABLE rc OUTPUT_VARIABLE referenceRows
    ERROR_VARIABLE referenceErr TIMEOUT 120)
if(NOT rc EQUAL 0)
    fail("tandem-cli detect --cascades-dir ${SOURCE_DIR}/cascades exited ${rc}: ${referenceErr}")
endif()
if(NOT installedRows STREQUAL referenceRows)
    fail("installed detect gave\n${installedRows}\nthe checkout's cascades give\n${referenceRows}")
endif()
foreach(cascade IN ITEMS wifi_all wifi_fb_extreme wifi_front_back wifi_side wifi_side_extreme)
    if(NOT installedRows MATCHES "\n0,${cascade},")
        fail("installed detect has no row of ${cascade}:\n${installedRows}")
    endif()
endforeach()
# The render shows the leader: one cascade is the frame's hit (selected=1, hit=1).
if(NOT installedRows MATCHES "\n0,wifi_[a-z_]+,[0-9]+,[0-9]+,[0-9]+,[0-9]+,[0-9]+,[0-9]+,1,1,")
    fail("installed detect found no leader in ${imageName}:\n${installedRows}")
endif()

# The installed tandem opens on the simulated world: frames go through the live pipeline.
execute_process(
    COMMAND "${CMAKE_COMMAND}" -E env QT_QPA_PLATFORM=offscreen "XDG_CONFIG_HOME=${work}/config"
        "${prefix}/${BINDIR}/tandem" --quit-after 3
    WORKING_DIRECTORY "${elsewhere}" RESULT_VARIABLE rc OUTPUT_VARIABLE guiOut
    ERROR_VARIABLE guiErr TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT guiOut MATCHES "frames=([0-9]+)")
    fail("installed tandem --quit-after 3 exited ${rc}: ${guiOut} ${guiErr}")
endif()
if(CMAKE_MATCH_1 EQUAL 0 OR guiErr MATCHES "no simulated world")
    fail("installed tandem did not run the simulated world: ${guiOut} ${guiErr}")
endif()

# With the shipped cascades gone, the installed tandem-cli names the folder it looked in.
file(RENAME "${data}/cascades" "${data}/cascades-away")
execute_process(COMMAND "${prefix}/${BINDIR}/tandem-cli" detect "${imageName}"
    WORKING_DIRECTORY "${elsewhere}" RESULT_VARIABLE rc OUTPUT_VARIABLE missingOut
    ERROR_VARIABLE missingErr TIMEOUT 120)
string(FIND "${missingErr}" "${data}/cascades" named)
if(NOT rc EQUAL 1 OR named EQUAL -1)
    fail("without ${data}/cascades, detect exited ${rc} with: ${missingErr}")
endif()

foreach(tool IN ITEMS DESKTOP_FILE_VALIDATE APPSTREAMCLI)
    if(NOT ${tool} OR NOT EXISTS "${${tool}}")
        fail("${tool} not found: install desktop-file-utils and appstream (scripts/dev does)")
    endif()
endforeach()
execute_process(COMMAND "${DESKTOP_FILE_VALIDATE}"
    "${prefix}/${DATADIR}/applications/${APP_ID}.desktop"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "")
    fail("desktop-file-validate: ${out}")
endif()
execute_process(COMMAND "${APPSTREAMCLI}" validate --no-net
    "${prefix}/${DATADIR}/metainfo/${APP_ID}.metainfo.xml"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
    fail("appstreamcli validate: ${out}")
endif()

file(REMOVE_RECURSE "${work}")
message(STATUS "test_install: ${prefix} complete; tandem-cli found its cascades there; ${guiOut}")
