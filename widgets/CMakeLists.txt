# tandem_widgets: reusable Qt widgets over the core's plain results.
add_library(tandem_widgets STATIC
    annotationview.cpp
    annotationview.h
    detectionview.cpp
    detectionview.h
    estimateplot.cpp
    estimateplot.h
    followpanel.cpp
    followpanel.h
    imageconvert.cpp
    imageconvert.h
    neighbourplot.cpp
    neighbourplot.h
    paintclock.h
    plotcanvas.cpp
    plotcanvas.h
    plotmath.cpp
    plotmath.h
    prcurveplot.cpp
    prcurveplot.h
    timeplot.cpp
    timeplot.h
    teleoppanel.cpp
    teleoppanel.h
    zoompan.cpp
    zoompan.h
)
target_include_directories(tandem_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_widgets
    PUBLIC
        tandem_core
        Qt6::Widgets
        Qt6::Charts
)
set_target_properties(tandem_widgets PROPERTIES AUTOMOC ON)
