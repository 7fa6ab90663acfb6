# The libFuzzer targets: a project of their own, because libFuzzer comes with clang and the main
# build uses g++. tests/CMakeLists.txt builds it as an ExternalProject for the bounded CTest
# runs; scripts/fuzz builds it alone for longer runs by hand. The Wifibot codec is pure C++, so
# nothing but the codec and its target is compiled; the imglab reader needs Qt Core
# (QXmlStreamReader) and OpenCV's core types, linked as they are (not instrumented).
cmake_minimum_required(VERSION 3.25)
project(TandemFuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
        "configure it with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(top ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
add_executable(fuzz_wifibotprotocol
    fuzzwifibotprotocol.cpp
    ${top}/core/robot/wifibotprotocol.cpp
    ${top}/core/robot/wifibotprotocol.h
)
target_include_directories(fuzz_wifibotprotocol PRIVATE ${top}/core)
target_compile_features(fuzz_wifibotprotocol PRIVATE cxx_std_20)
target_compile_options(fuzz_wifibotprotocol PRIVATE ${sanitizers} -Wall -Wextra -Wpedantic)
target_link_options(fuzz_wifibotprotocol PRIVATE ${sanitizers})

find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
find_package(OpenCV REQUIRED COMPONENTS core)
add_executable(fuzz_imglabdataset
    fuzzimglabdataset.cpp
    ${top}/core/annotation/imglabdataset.cpp
    ${top}/core/annotation/imglabdataset.h
)
target_include_directories(fuzz_imglabdataset PRIVATE ${top}/core)
target_include_directories(fuzz_imglabdataset SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_features(fuzz_imglabdataset PRIVATE cxx_std_20)
target_compile_definitions(fuzz_imglabdataset PRIVATE QT_NO_CAST_FROM_ASCII)
target_compile_options(fuzz_imglabdataset PRIVATE ${sanitizers} -Wall -Wextra -Wpedantic)
target_link_options(fuzz_imglabdataset PRIVATE ${sanitizers})
target_link_libraries(fuzz_imglabdataset PRIVATE Qt6::Core opencv_core)
