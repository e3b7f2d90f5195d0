# libFuzzer targets, one per reader of outside data (docs/fuzzing.md). Built with the `fuzz`
# preset (clang-14). Each target links core built with the same instrumentation.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "Fuzz targets need clang: use the `fuzz` preset")
endif()
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
target_compile_options(shaftwatch_core PRIVATE ${fuzz_flags})
target_link_options(shaftwatch_core PUBLIC -fsanitize=address,undefined)

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src IN LISTS fuzz_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE shaftwatch_core)
endforeach()
