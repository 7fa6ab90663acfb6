# Flags shared by every Tandem target, through one INTERFACE target (never CMAKE_CXX_FLAGS).
add_library(tandem_options INTERFACE)
target_compile_features(tandem_options INTERFACE cxx_std_20)
target_compile_options(tandem_options INTERFACE -Wall -Wextra -Wpedantic)
# __FILE__ (CV_Assert, CV_Error, Q_ASSERT) relative to the checkout in every file, never the
# checkout's own path: tests/install checks the installed binaries for it. A per-file list
# missed the next file that asserted.
target_compile_options(tandem_options INTERFACE -fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
target_compile_definitions(tandem_options INTERFACE
    QT_NO_CAST_FROM_ASCII
    QT_NO_CONTEXTLESS_CONNECT
    QT_NO_KEYWORDS)
