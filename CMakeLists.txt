cmake_minimum_required(VERSION 3.25)

project(Tandem
    VERSION 0.1.0
    DESCRIPTION "Workbench for visual leader-follower tracking of mobile robots"
    LANGUAGES CXX)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network Widgets Charts Test LinguistTools)
# video: the MIL tracker; tracking (opencv-contrib, in Debian's libopencv-dev): KCF, when there.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio objdetect features2d ml video
    OPTIONAL_COMPONENTS tracking)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(benchmark QUIET)

qt_standard_project_setup()

include(cmake/TandemOptions.cmake)
include(cmake/TandemInstallDirs.cmake)

enable_testing()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(resources)
add_subdirectory(app)
add_subdirectory(dist)
add_subdirectory(tests)
