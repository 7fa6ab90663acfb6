# The Wifibot codec's libFuzzer target: a project of its own, because libFuzzer comes with clang
# and the main build uses g++. tests/CMakeLists.txt builds it as an ExternalProject for the
# bounded CTest run; scripts/fuzz builds it alone for longer runs by hand. The codec is pure C++,
# so nothing but the codec and this file is compiled.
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
