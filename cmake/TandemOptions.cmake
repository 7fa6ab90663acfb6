# Flags shared by every Tandem target, through one INTERFACE target (never CMAKE_CXX_FLAGS).
add_library(tandem_options INTERFACE)
target_compile_features(tandem_options INTERFACE cxx_std_20)
target_compile_options(tandem_options INTERFACE -Wall -Wextra -Wpedantic)
target_compile_definitions(tandem_options INTERFACE
    QT_NO_CAST_FROM_ASCII
    QT_NO_CONTEXTLESS_CONNECT
    QT_NO_KEYWORDS)
