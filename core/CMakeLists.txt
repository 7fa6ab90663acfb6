# tandem_core: the whole robotics core. Qt Core/Network, OpenCV and Eigen only: never Widgets or
# Charts (the link line below is what enforces it).
add_library(tandem_core STATIC
    annotation/boxpropagator.cpp
    annotation/boxpropagator.h
    annotation/datasetconvert.cpp
    annotation/datasetconvert.h
    annotation/datasetdocument.cpp
    annotation/datasetdocument.h
    annotation/datasetjournal.cpp
    annotation/datasetjournal.h
    annotation/datasetimport.cpp
    annotation/datasetimport.h
    annotation/imglabdataset.cpp
    annotation/imglabdataset.h
    bow/bowkind.cpp
    bow/bowkind.h
    bow/bowmodel.cpp
    bow/bowmodel.h
    bow/bowscanner.cpp
    bow/bowscanner.h
    bow/bowtrainer.cpp
    bow/bowtrainer.h
    bow/densesift.cpp
    bow/densesift.h
    estimation/hungarian.cpp
    estimation/hungarian.h
    estimation/distancemodel.cpp
    estimation/distancemodel.h
    estimation/ekf.cpp
    estimation/ekf.h
    estimation/profilefile.cpp
    estimation/rowprofile.cpp
    estimation/rowprofile.h
    estimation/profilefile.h
    estimation/measurementfilters.cpp
    estimation/measurementfilters.h
    estimation/orderstatistics.cpp
    estimation/orderstatistics.h
    evaluation/cascadeevaluation.cpp
    evaluation/cascadeevaluation.h
    evaluation/datasetevaluation.cpp
    evaluation/datasetevaluation.h
    evaluation/imagetable.cpp
    evaluation/imagetable.h
    evaluation/posturetable.cpp
    evaluation/posturetable.h
    install/datapaths.cpp
    install/datapaths.h
    control/agenttracker.cpp
    control/agenttracker.h
    control/followcontroller.cpp
    control/followcontroller.h
    control/followloop.cpp
    control/followloop.h
    detection/cascadebank.cpp
    detection/cascadebank.h
    detection/autogain.cpp
    detection/decision.cpp
    detection/decision.h
    detection/detectionformat.cpp
    detection/detectionformat.h
    detection/detectionresult.h
    detection/detector.cpp
    detection/detectorfactory.cpp
    detection/detectorfactory.h
    detection/detectorkind.cpp
    detection/detectorkind.h
    detection/detector.h
    detection/stumpcascade.cpp
    detection/stumpcascade.h
    detection/orientation.cpp
    detection/orientation.h
    detection/neighbours.cpp
    detection/neighbours.h
    detection/searchoptions.h
    detection/viewclass.cpp
    detection/viewclass.h
    robot/odometry.cpp
    robot/odometry.h
    robot/robotlink.h
    robot/tcprobotlink.cpp
    robot/tcprobotlink.h
    robot/wifibotprotocol.cpp
    robot/wifibotprotocol.h
    robot/wifibotmodel.h
    sim/crossingrobots.cpp
    sim/crossingrobots.h
    sim/datasetrenderer.cpp
    sim/datasetrenderer.h
    sim/followrecording.cpp
    sim/followrecording.h
    sim/followsimulation.cpp
    sim/followsimulation.h
    sim/kinematics.cpp
    sim/kinematics.h
    sim/mjpegserver.cpp
    sim/mjpegserver.h
    sim/renderer.cpp
    sim/renderer.h
    sim/scene.cpp
    sim/scene.h
    sim/simcamerastreamer.cpp
    sim/simcamerastreamer.h
    sim/simrobotlink.cpp
    sim/simrobotlink.h
    sim/simrobots.cpp
    sim/simrobots.h
    sim/simsession.cpp
    sim/simsession.h
    sim/simulatedsource.cpp
    sim/simulatedsource.h
    sim/lighting.cpp
    sim/lighting.h
    sim/simworld.cpp
    sim/simworld.h
    sim/wifibotsimserver.cpp
    sim/wifibotsimserver.h
    training/cascademodel.cpp
    training/cascademodel.h
    training/cascadetrainer.cpp
    training/cascadetrainer.h
    training/splitmix.h
    training/trainingjob.cpp
    training/trainingjob.h
    training/samplegenerator.cpp
    training/samplegenerator.h
    training/haarfeature.cpp
    training/haarfeature.h
    training/lbpfeature.cpp
    training/lbpfeature.h
    video/framesource.cpp
    video/framesource.h
    video/imagefoldersource.cpp
    video/imagefoldersource.h
    video/replaysource.cpp
    video/replaysource.h
    video/sessionformat.cpp
    video/sessiondetector.cpp
    video/sessiondetector.h
    video/sessionformat.h
    video/sessionrecorder.cpp
    video/sessionrecorder.h
    video/threadedcapture.cpp
    video/threadedcapture.h
    video/videocapturesource.cpp
    video/videocapturesource.h
)
target_include_directories(tandem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_core
    PUBLIC
        tandem_options
        Qt6::Core
        Qt6::Network
        ${OpenCV_LIBS}
        Eigen3::Eigen
)
target_include_directories(tandem_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
set_target_properties(tandem_core PROPERTIES AUTOMOC ON)
if(OpenCV_tracking_FOUND)
    set_source_files_properties(annotation/boxpropagator.cpp
        PROPERTIES COMPILE_DEFINITIONS TANDEM_HAVE_OPENCV_TRACKING)
endif()

# The shipped files relative to the executable (cmake/TandemInstallDirs.cmake): no absolute path.
set_source_files_properties(install/datapaths.cpp
    PROPERTIES COMPILE_DEFINITIONS TANDEM_DATA_FROM_BINDIR="${TANDEM_DATA_FROM_BINDIR}")

# The Haar evaluator must round exactly as OpenCV does: no fused multiply-add, ever (its AVX2
# path is chosen at run time, per function, so the file itself stays baseline x86-64).
set_source_files_properties(detection/stumpcascade.cpp training/haarfeature.cpp
    PROPERTIES COMPILE_OPTIONS "-O3;-ffp-contract=off")
# CV_Assert keeps __FILE__ in the binary: relative to the checkout, never the checkout's own path
# (tests/install checks the installed binaries for it).
set_property(SOURCE detection/stumpcascade.cpp training/haarfeature.cpp bow/bowscanner.cpp
    bow/densesift.cpp
    APPEND PROPERTY COMPILE_OPTIONS -fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
