# shaftwatch_core: everything that is not GUI. No Qt and no VTK here (DESIGN.md).
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(shaftwatch_core STATIC ${core_sources})
add_library(ShaftWatch::core ALIAS shaftwatch_core)
target_include_directories(shaftwatch_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(shaftwatch_core PUBLIC
  SHAFTWATCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(shaftwatch_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE ${OpenCV_LIBS} TIFF::TIFF Threads::Threads)
target_include_directories(shaftwatch_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(shaftwatch_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
shaftwatch_set_warnings(shaftwatch_core)
