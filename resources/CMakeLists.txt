# Files compiled into the app: icons. Linked as an object library so the resources register
# themselves without Q_INIT_RESOURCE.
add_library(tandem_resources STATIC)
target_link_libraries(tandem_resources PRIVATE Qt6::Core)
qt_add_resources(tandem_resources tandem_resources
    PREFIX /
    FILES
        icons/record.png
        icons/tandem.png
)
