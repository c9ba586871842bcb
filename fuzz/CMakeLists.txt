# fuzz/: generators of (degenerate) contact sets, differential runs and shrinking.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(exactgrasp_fuzz ${fuzz_sources})
exactgrasp_library(exactgrasp_fuzz fuzz)
# engines.hpp runs the fast engines and reads grasp lists.
target_link_libraries(exactgrasp_fuzz PUBLIC exactgrasp_exact exactgrasp_fast exactgrasp_verify exactgrasp_spatial)
if(EXACTGRASP_LIBFUZZER)  # libFuzzer harnesses (clang; docs/fuzzing.md)
  add_subdirectory(libfuzzer)
endif()
