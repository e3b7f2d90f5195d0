# Google Benchmark programs; scripts/bench runs them and stores JSON in bench/results/.
find_package(benchmark REQUIRED)
# PCL's readers are the peer the readers are measured against, in the same run. Linked through
# pkg-config (TOOLCHAIN.md item 2); used only here and in the tests, never in core.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCL_IO IMPORTED_TARGET pcl_io)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE shaftwatch_core benchmark::benchmark)
  if(PCL_IO_FOUND)
    target_link_libraries(${name} PRIVATE PkgConfig::PCL_IO)
    target_compile_definitions(${name} PRIVATE SHAFTWATCH_HAVE_PCL_IO=1)
  endif()
  shaftwatch_set_warnings(${name})
endforeach()
