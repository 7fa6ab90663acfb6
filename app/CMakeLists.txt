# The shipped files (cascades, profile, sim-leader.png) are found at run time: tandem::dataPath.
set(TANDEM_PATH_DEFINITIONS
    TANDEM_VERSION="${PROJECT_VERSION}"
    TANDEM_STOCK_CASCADES_DIR="/usr/share/opencv4/haarcascades"
    TANDEM_DEFAULT_IMAGE="/usr/share/doc/opencv-doc/examples/data/messi5.jpg"
)

# The GUI's window classes, in a library so that the GUI tests drive the very same code.
add_library(tandem_gui STATIC
    gui/annotationeditor.cpp
    gui/annotationeditor.h
    gui/boxescommand.cpp
    gui/boxescommand.h
    gui/capturestatelabel.cpp
    gui/capturestatelabel.h
    gui/cascadespanel.cpp
    gui/cascadespanel.h
    gui/datasetimagemodel.cpp
    gui/datasetimagemodel.h
    gui/framecache.cpp
    gui/framecache.h
    gui/appsettings.cpp
    gui/appsettings.h
    gui/connectdialog.cpp
    gui/connectdialog.h
    gui/decisiontext.cpp
    gui/decisiontext.h
    gui/evaluationpanel.cpp
    gui/evaluationpanel.h
    gui/imagetablepanel.cpp
    gui/imagetablepanel.h
    gui/liverun.cpp
    gui/liverun.h
    gui/livesimulation.cpp
    gui/livesession.cpp
    gui/livesession.h
    gui/livesimulation.h
    gui/livesource.cpp
    gui/livesource.h
    gui/mainwindow.cpp
    gui/mainwindow.h
    gui/plotscheduler.cpp
    gui/plotscheduler.h
    gui/recordingcontrol.cpp
    gui/recordingcontrol.h
    gui/robotconnection.cpp
    gui/robotconnection.h
    gui/robotfollower.cpp
    gui/robotfollower.h
    gui/robotfollowing.cpp
    gui/robotfollowing.h
    gui/stilldetection.cpp
    gui/stilldetection.h
    gui/thresholdspanel.cpp
    gui/thresholdspanel.h
    gui/traincascadepanel.cpp
    gui/traincascadepanel.h
    gui/workerguard.h
)
target_include_directories(tandem_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
target_link_libraries(tandem_gui PUBLIC tandem_widgets tandem_resources)
set_target_properties(tandem_gui PROPERTIES AUTOMOC ON)

qt_add_executable(tandem gui/main.cpp)
target_compile_definitions(tandem PRIVATE ${TANDEM_PATH_DEFINITIONS})
target_link_libraries(tandem PRIVATE tandem_gui)
set_target_properties(tandem PROPERTIES WIN32_EXECUTABLE ON MACOSX_BUNDLE ON)

qt_add_translations(tandem
    TS_FILES
        ${PROJECT_SOURCE_DIR}/translations/tandem_hr.ts
        ${PROJECT_SOURCE_DIR}/translations/tandem_fr.ts
    SOURCES
        gui/main.cpp
        gui/annotationeditor.cpp
        gui/appsettings.cpp
        gui/capturestatelabel.cpp
        gui/cascadespanel.cpp
        gui/connectdialog.cpp
        gui/decisiontext.cpp
        gui/evaluationpanel.cpp
        gui/framecache.cpp
        gui/imagetablepanel.cpp
        gui/liverun.cpp
        gui/livesession.cpp
        gui/livesimulation.cpp
        gui/livesource.cpp
        gui/mainwindow.cpp
        gui/mainwindow.h
        gui/recordingcontrol.cpp
        gui/robotconnection.cpp
        gui/robotfollower.cpp
        gui/robotfollowing.cpp
        gui/stilldetection.cpp
        gui/thresholdspanel.cpp
        gui/traincascadepanel.cpp
        ${PROJECT_SOURCE_DIR}/widgets/annotationview.cpp
        ${PROJECT_SOURCE_DIR}/widgets/detectionview.cpp
        ${PROJECT_SOURCE_DIR}/widgets/estimateplot.cpp
        ${PROJECT_SOURCE_DIR}/widgets/followpanel.cpp
        ${PROJECT_SOURCE_DIR}/widgets/neighbourplot.cpp
        ${PROJECT_SOURCE_DIR}/widgets/prcurveplot.cpp
        ${PROJECT_SOURCE_DIR}/widgets/teleoppanel.cpp
        ${PROJECT_SOURCE_DIR}/widgets/timeplot.cpp
    LUPDATE_OPTIONS -no-obsolete -locations none
)

add_executable(tandem-cli
    cli/cliutil.cpp
    cli/cliutil.h
    cli/progressbar.cpp
    cli/progressbar.h
    cli/datasetcommand.cpp
    cli/datasetcommand.h
    cli/detectcommand.cpp
    cli/detectcommand.h
    cli/drivecommand.cpp
    cli/drivecommand.h
    cli/evaluatecommand.cpp
    cli/evaluatecommand.h
    cli/followcommand.cpp
    cli/followcommand.h
    cli/followcsv.cpp
    cli/followcsv.h
    cli/followrobot.cpp
    cli/followrobot.h
    cli/interruptwatch.cpp
    cli/interruptwatch.h
    cli/main.cpp
    cli/posturescommand.cpp
    cli/posturescommand.h
    cli/rendercommand.cpp
    cli/rendercommand.h
    cli/replaycommand.cpp
    cli/replaycommand.h
    cli/simservecommand.cpp
    cli/simservecommand.h
    cli/trainbowcommand.cpp
    cli/trainbowcommand.h
    cli/traincommand.cpp
    cli/traincommand.h
)
target_compile_definitions(tandem-cli PRIVATE ${TANDEM_PATH_DEFINITIONS})
target_link_libraries(tandem-cli PRIVATE tandem_core)
