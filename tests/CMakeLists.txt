find_package(GTest REQUIRED)
include(GoogleTest)

# Real scans that nobody on this project made (../shared/data/real, see its README).
set(SHAFTWATCH_REAL_DATA "${PROJECT_SOURCE_DIR}/../shared/data/real")

# Unit tests of core: one executable, one ctest entry per test.
file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(shaftwatch_core_tests ${core_test_sources} support/TestSupport.cpp
  support/ShaftScenes.cpp support/AlignScenes.cpp support/ChangeScenes.cpp
  support/ChangeScorer.cpp)
target_include_directories(shaftwatch_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# OpenCV decodes the PNGs the slice renderer writes and the real RGB-D depth images.
target_link_libraries(shaftwatch_core_tests PRIVATE shaftwatch_core GTest::gtest GTest::gtest_main
  TIFF::TIFF ${OpenCV_LIBS})
target_include_directories(shaftwatch_core_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(shaftwatch_core_tests PRIVATE
  SHAFTWATCH_REAL_DATA="${SHAFTWATCH_REAL_DATA}")
shaftwatch_set_warnings(shaftwatch_core_tests)

# PCL is used only here, as an independent writer of PCD files to check our reader against.
# Linked through pkg-config (TOOLCHAIN.md item 2).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCL_IO IMPORTED_TARGET pcl_io)
if(PCL_IO_FOUND)
  target_link_libraries(shaftwatch_core_tests PRIVATE PkgConfig::PCL_IO)
  target_compile_definitions(shaftwatch_core_tests PRIVATE SHAFTWATCH_HAVE_PCL_IO=1)
endif()
gtest_discover_tests(shaftwatch_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# The slow suite (minutes per test): long simulated campaigns. Not in the default ctest preset;
# `scripts/test --slow` runs it.
file(GLOB slow_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slow/*.cpp)
add_executable(shaftwatch_slow_tests ${slow_test_sources} support/TestSupport.cpp
  support/AlignScenes.cpp support/ChangeScenes.cpp support/ChangeScorer.cpp)
target_include_directories(shaftwatch_slow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shaftwatch_slow_tests PRIVATE shaftwatch_core GTest::gtest GTest::gtest_main)
target_compile_definitions(shaftwatch_slow_tests PRIVATE
  SHAFTWATCH_REAL_DATA="${SHAFTWATCH_REAL_DATA}")
shaftwatch_set_warnings(shaftwatch_slow_tests)
gtest_discover_tests(shaftwatch_slow_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)

# End-to-end tests of the shaftwatch command line.
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(shaftwatch_cli_tests ${cli_test_sources} support/TestSupport.cpp)
target_include_directories(shaftwatch_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shaftwatch_cli_tests PRIVATE shaftwatch_core GTest::gtest GTest::gtest_main)
target_compile_definitions(shaftwatch_cli_tests PRIVATE
  SHAFTWATCH_EXE="$<TARGET_FILE:shaftwatch>" SHAFTWATCH_REAL_DATA="${SHAFTWATCH_REAL_DATA}")
add_dependencies(shaftwatch_cli_tests shaftwatch)
shaftwatch_set_warnings(shaftwatch_cli_tests)
gtest_discover_tests(shaftwatch_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# Widget tests (QtTest), one executable per tests/ui/test_<topic>.cpp, run under xvfb-run by
# scripts/test (the 3D view needs an X display, TOOLCHAIN.md item 6).
if(SHAFTWATCH_BUILD_GUI)
  file(GLOB ui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/test_*.cpp)
  foreach(source IN LISTS ui_test_sources)
    get_filename_component(topic ${source} NAME_WE)
    string(REPLACE "test_" "" topic ${topic})
    set(target shaftwatch_ui_test_${topic})
    add_executable(${target} ${source} support/TestSupport.cpp)
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE shaftwatch_ui Qt6::Test)
    target_compile_definitions(${target} PRIVATE SHAFTWATCH_REAL_DATA="${SHAFTWATCH_REAL_DATA}"
                               SHAFTWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    shaftwatch_set_warnings(${target})
    add_test(NAME ui.${topic} COMMAND ${target})
    set_tests_properties(ui.${topic} PROPERTIES LABELS ui TIMEOUT 600)
  endforeach()
endif()
