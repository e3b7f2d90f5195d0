# Google Benchmark programs; scripts/bench runs them and stores JSON in bench/results/.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE shaftwatch_core benchmark::benchmark)
  shaftwatch_set_warnings(${name})
endforeach()
