# Benchmarks (Google Benchmark): built with the project, run by hand (see README), never by CTest.
if(NOT benchmark_FOUND)
    message(STATUS "Google Benchmark not found: benchmarks are not built")
    return()
endif()

add_executable(bench_detection benchdetection.cpp)
target_link_libraries(bench_detection PRIVATE tandem_testsupport benchmark::benchmark)

add_executable(bench_render benchrender.cpp)
target_link_libraries(bench_render PRIVATE tandem_core benchmark::benchmark)

add_executable(bench_annotation benchannotation.cpp)
target_link_libraries(bench_annotation PRIVATE tandem_gui benchmark::benchmark)

add_executable(bench_bow benchbow.cpp)
target_link_libraries(bench_bow PRIVATE tandem_core benchmark::benchmark)

add_executable(bench_plot benchplot.cpp)
target_link_libraries(bench_plot PRIVATE tandem_widgets benchmark::benchmark)
