# shaftwatch_ui: the Qt6 widgets. VTK joins when the 3D view arrives (issue 6), hosted in a
# widget of our own, never through VTK's Qt5-built GUISupportQt (TOOLCHAIN.md item 1).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets)
set(CMAKE_AUTOMOC ON)

file(GLOB ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(shaftwatch_ui STATIC ${ui_sources})
target_link_libraries(shaftwatch_ui PUBLIC shaftwatch_core Qt6::Widgets)
target_compile_definitions(shaftwatch_ui PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
shaftwatch_set_warnings(shaftwatch_ui)
