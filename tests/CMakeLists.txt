# One QtTest executable per file, registered with CTest and labelled core, gui, cli, sim or slow.
set(TANDEM_TEST_DEFINITIONS
    TANDEM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    TANDEM_OPENCV_DATA_DIR="/usr/share/doc/opencv-doc/examples/data"
    TANDEM_STOCK_CASCADES_DIR="/usr/share/opencv4/haarcascades"
    TANDEM_STOCK_LBP_DIR="/usr/share/opencv4/lbpcascades"
    TANDEM_CASCADES_DIR="${PROJECT_SOURCE_DIR}/cascades"
)

add_library(tandem_testsupport STATIC support/testsupport.cpp support/testsupport.h)
target_include_directories(tandem_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(tandem_testsupport PUBLIC ${TANDEM_TEST_DEFINITIONS})
target_link_libraries(tandem_testsupport PUBLIC tandem_core Qt6::Test)

# tandem_add_test(<name> SOURCES <files> LABELS <labels> [LIBRARIES <libs>] [ENVIRONMENT <vars>]
#                 [CLI])   CLI: the test runs tandem-cli, found through TANDEM_CLI
function(tandem_add_test name)
    cmake_parse_arguments(T "CLI" "" "SOURCES;LABELS;LIBRARIES;ENVIRONMENT" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    if(T_CLI)
        target_compile_definitions(${name} PRIVATE TANDEM_CLI="$<TARGET_FILE:tandem-cli>")
        add_dependencies(${name} tandem-cli)
    endif()
    target_link_libraries(${name} PRIVATE tandem_testsupport ${T_LIBRARIES})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${T_ENVIRONMENT}")
endfunction()

tandem_add_test(test_viewclass SOURCES core/testviewclass.cpp LABELS core)
tandem_add_test(test_neighbours SOURCES core/testneighbours.cpp LABELS core)
tandem_add_test(test_decision SOURCES core/testdecision.cpp LABELS core)
tandem_add_test(test_orientation SOURCES core/testorientation.cpp LABELS core)
tandem_add_test(test_cascadebank SOURCES core/testcascadebank.cpp LABELS core)
tandem_add_test(test_detector SOURCES core/testdetector.cpp LABELS core)
tandem_add_test(test_detectorsearch SOURCES core/testdetectorsearch.cpp LABELS core)
tandem_add_test(test_stumpcascade SOURCES core/teststumpcascade.cpp LABELS core)
tandem_add_test(test_tracking SOURCES core/testtracking.cpp LABELS core)
tandem_add_test(test_wifibotprotocol SOURCES core/testwifibotprotocol.cpp LABELS core)
tandem_add_test(test_evaluation SOURCES core/testevaluation.cpp LABELS core)
tandem_add_test(test_datasetevaluation SOURCES core/testdatasetevaluation.cpp LABELS core)
tandem_add_test(test_estimation SOURCES core/testestimation.cpp LABELS core)
tandem_add_test(test_followcontroller SOURCES core/testfollowcontroller.cpp LABELS core)
tandem_add_test(test_followloop SOURCES core/testfollowloop.cpp LABELS core)
tandem_add_test(test_hungarian SOURCES core/testhungarian.cpp LABELS core)
tandem_add_test(test_agenttracker SOURCES core/testagenttracker.cpp LABELS core)
tandem_add_test(test_tcprobotlink SOURCES core/testtcprobotlink.cpp LABELS core)
tandem_add_test(test_odometry SOURCES core/testodometry.cpp LABELS core)
tandem_add_test(test_training SOURCES core/testtraining.cpp LABELS core)
tandem_add_test(test_framesource SOURCES core/testframesource.cpp LABELS core)
tandem_add_test(test_threadedcapture SOURCES core/testthreadedcapture.cpp LABELS core CLI)
tandem_add_test(test_session SOURCES core/testsession.cpp LABELS core)
tandem_add_test(test_datapaths SOURCES core/testdatapaths.cpp LABELS core)
target_compile_definitions(test_datapaths PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_datapaths tandem_data)
tandem_add_test(test_boxpropagator SOURCES core/testboxpropagator.cpp LABELS core)
tandem_add_test(test_imglabdataset SOURCES core/testimglabdataset.cpp LABELS core)
tandem_add_test(test_bow SOURCES core/testbow.cpp LABELS core)
# Tandem's imglab files against dlib 19.24's own reader and writer (Debian: libdlib-dev).
find_library(TANDEM_DLIB dlib)
find_path(TANDEM_DLIB_INCLUDE dlib/data_io/image_dataset_metadata.h)
if(NOT TANDEM_DLIB OR NOT TANDEM_DLIB_INCLUDE)
    message(FATAL_ERROR "test_imglab_dlib needs dlib (Debian: libdlib-dev, which scripts/dev "
        "installs)")
endif()
tandem_add_test(test_imglab_dlib SOURCES core/testimglabdlib.cpp LABELS core
    LIBRARIES ${TANDEM_DLIB})
target_include_directories(test_imglab_dlib SYSTEM PRIVATE ${TANDEM_DLIB_INCLUDE})

tandem_add_test(test_kinematics SOURCES sim/testkinematics.cpp LABELS sim)
tandem_add_test(test_renderer SOURCES sim/testrenderer.cpp LABELS sim)
tandem_add_test(test_inprocess SOURCES sim/testinprocess.cpp LABELS sim)
tandem_add_test(test_simserver SOURCES sim/testsimserver.cpp LABELS sim)
tandem_add_test(test_simserve_cli SOURCES sim/testsimservecli.cpp LABELS sim CLI)
tandem_add_test(test_render_cli SOURCES sim/testrendercli.cpp LABELS sim CLI)
tandem_add_test(test_multirobot SOURCES sim/testmultirobot.cpp LABELS sim CLI)

tandem_add_test(test_cli_detect SOURCES cli/testclidetect.cpp LABELS cli CLI)
tandem_add_test(test_cli_evaluate_dataset SOURCES cli/testclievaluatedataset.cpp LABELS cli CLI)
# The README's figures on 200 renders: minutes of detection.
tandem_add_test(test_cli_evaluate_quality SOURCES cli/testclievaluatequality.cpp LABELS cli slow
    CLI)
tandem_add_test(test_cli_dataset SOURCES cli/testclidataset.cpp LABELS cli CLI)

tandem_add_test(test_cli_train SOURCES cli/testclitrain.cpp LABELS cli CLI)
tandem_add_test(test_cli_train_bow SOURCES cli/testclitrainbow.cpp LABELS cli CLI)
tandem_add_test(test_cli_follow SOURCES cli/testclifollow.cpp LABELS cli CLI)
tandem_add_test(test_cli_replay SOURCES cli/testclireplay.cpp LABELS cli CLI)
tandem_add_test(test_cli_drive SOURCES cli/testclidrive.cpp LABELS cli CLI)

# An install into a temporary prefix outside the checkout (tests/install/checkinstall.cmake): the
# installed tandem-cli finds the shipped cascades with the source tree out of reach, the installed
# tandem opens the simulated world, no installed binary holds a path of the checkout, and the
# desktop entry and AppStream file validate. It installs the built binaries: build first.
find_program(TANDEM_DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(TANDEM_APPSTREAMCLI appstreamcli)
add_test(NAME test_install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DBUILD_CLI=$<TARGET_FILE:tandem-cli> -DIMAGE=${PROJECT_SOURCE_DIR}/docs/sim-leader.png
        -DAPP_ID=${TANDEM_APP_ID} -DBINDIR=${CMAKE_INSTALL_BINDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR}
        -DDESKTOP_FILE_VALIDATE=${TANDEM_DESKTOP_FILE_VALIDATE}
        -DAPPSTREAMCLI=${TANDEM_APPSTREAMCLI}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/install/checkinstall.cmake)
# Only this test writes the build tree's install_manifest.txt; the lock keeps a second one apart.
set_tests_properties(test_install PROPERTIES LABELS cli RESOURCE_LOCK tandem_install TIMEOUT 300)

# The GUI tests keep their settings apart from the user's (XDG_CONFIG_HOME).
set(TANDEM_GUI_TEST_ENVIRONMENT QT_QPA_PLATFORM=offscreen
    XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-test-config)
tandem_add_test(test_mainwindow SOURCES gui/testmainwindow.cpp LABELS gui
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_livesources SOURCES gui/testlivesources.cpp LABELS gui CLI
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_bowwindow SOURCES gui/testbowwindow.cpp LABELS gui CLI
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_teleoppanel SOURCES gui/testteleoppanel.cpp LABELS gui
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_detectionview SOURCES gui/testdetectionview.cpp LABELS gui
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_estimateplot SOURCES gui/testestimateplot.cpp LABELS gui
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_plotmath SOURCES gui/testplotmath.cpp LABELS gui LIBRARIES tandem_widgets)
tandem_add_test(test_plotcanvas SOURCES gui/testplotcanvas.cpp LABELS gui
    LIBRARIES tandem_widgets ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_imagetable SOURCES gui/testimagetable.cpp LABELS gui
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_evaluationpanel SOURCES gui/testevaluationpanel.cpp LABELS gui
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_traincascade SOURCES gui/testtraincascade.cpp LABELS gui
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
tandem_add_test(test_decisiontext SOURCES gui/testdecisiontext.cpp LABELS gui
    LIBRARIES tandem_gui)
tandem_add_test(test_annotationeditor SOURCES gui/testannotationeditor.cpp LABELS gui
    LIBRARIES tandem_gui ENVIRONMENT ${TANDEM_GUI_TEST_ENVIRONMENT})
target_compile_definitions(test_annotationeditor PRIVATE TANDEM_GUI="$<TARGET_FILE:tandem>")
add_dependencies(test_annotationeditor tandem)
tandem_add_test(test_gui_launch SOURCES gui/testguilaunch.cpp LABELS gui CLI LIBRARIES Qt6::Gui
    ENVIRONMENT XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-test-config)
target_compile_definitions(test_gui_launch PRIVATE TANDEM_GUI="$<TARGET_FILE:tandem>")
add_dependencies(test_gui_launch tandem)

# Croatian and French complete: every tr() string of the GUI's sources (all of them, so a
# file left out of qt_add_translations shows up too) has a translation in both .ts files.
file(GLOB TANDEM_GUI_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/app/gui/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/*.h
    ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
add_test(NAME test_translations
    COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
        "-DSOURCES=${TANDEM_GUI_SOURCES}"
        "-DTS_FILES=${PROJECT_SOURCE_DIR}/translations/tandem_hr.ts;${PROJECT_SOURCE_DIR}/translations/tandem_fr.ts"
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/translations-check
        -P ${CMAKE_CURRENT_SOURCE_DIR}/translations/checktranslations.cmake)
set_tests_properties(test_translations PROPERTIES LABELS gui)

# The libFuzzer targets (the Wifibot codec, the imglab reader), built with clang as a project of
# their own (tests/fuzz) and run for a bounded time; any broken invariant or sanitizer report
# fails the test. scripts/fuzz runs them longer by hand.
option(TANDEM_FUZZ "Build the Wifibot codec's libFuzzer target with clang and test with it" ON)
if(TANDEM_FUZZ)
    find_program(TANDEM_CLANGXX NAMES clang++-14 clang++)
    if(NOT TANDEM_CLANGXX)
        message(FATAL_ERROR "The codec's fuzz test needs clang++ with libFuzzer (Debian: clang-14 "
            "libclang-rt-14-dev, which scripts/dev installs); -DTANDEM_FUZZ=OFF leaves it out")
    endif()
    include(ExternalProject)
    set(fuzzBuild ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
    ExternalProject_Add(fuzz_wifibotprotocol
        SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
        BINARY_DIR ${fuzzBuild}
        CMAKE_ARGS -DCMAKE_CXX_COMPILER=${TANDEM_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
        BUILD_ALWAYS ON
        BUILD_BYPRODUCTS ${fuzzBuild}/fuzz_wifibotprotocol ${fuzzBuild}/fuzz_imglabdataset
        INSTALL_COMMAND ""
    )
    # New inputs go to the build tree; the committed seeds are only read.
    set(fuzzRun ${CMAKE_CURRENT_BINARY_DIR}/fuzz-run)
    file(MAKE_DIRECTORY ${fuzzRun}/corpus ${fuzzRun}/artifacts)
    add_test(NAME fuzz_wifibotprotocol
        COMMAND ${fuzzBuild}/fuzz_wifibotprotocol -max_total_time=20 -runs=2000000 -timeout=10
            -print_final_stats=1 -artifact_prefix=${fuzzRun}/artifacts/
            ${fuzzRun}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
    set_tests_properties(fuzz_wifibotprotocol PROPERTIES LABELS "core;fuzz" TIMEOUT 300)
    # The imglab reader: never a crash; what loads saves and reloads to the same dataset.
    set(imglabRun ${CMAKE_CURRENT_BINARY_DIR}/fuzz-run-imglab)
    file(MAKE_DIRECTORY ${imglabRun}/corpus ${imglabRun}/artifacts)
    add_test(NAME fuzz_imglabdataset
        COMMAND ${fuzzBuild}/fuzz_imglabdataset -max_total_time=15 -timeout=10
            -print_final_stats=1 -artifact_prefix=${imglabRun}/artifacts/
            ${imglabRun}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus-imglab)
    set_tests_properties(fuzz_imglabdataset PROPERTIES LABELS "core;fuzz" TIMEOUT 300)
    find_program(TANDEM_LLVM_SYMBOLIZER NAMES llvm-symbolizer llvm-symbolizer-14
        HINTS /usr/lib/llvm-14/bin)
    if(TANDEM_LLVM_SYMBOLIZER)
        set_tests_properties(fuzz_wifibotprotocol fuzz_imglabdataset PROPERTIES
            ENVIRONMENT ASAN_SYMBOLIZER_PATH=${TANDEM_LLVM_SYMBOLIZER})
    endif()
endif()

add_subdirectory(bench)
