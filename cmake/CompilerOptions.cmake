# Per-target warnings, in the manner of kiss-icp's cmake/CompilerOptions.cmake: nothing is set
# globally, each of our targets opts in. -Wnull-dereference is left out: at -O3 GCC 12 reports it
# inside std::vector::resize (a false positive in libstdc++).
function(shaftwatch_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
    -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(SHAFTWATCH_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
