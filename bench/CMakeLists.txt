# Benchmarks (not tests): see docs/benchmarks.md for the commands and results.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE exactgrasp_verify exactgrasp_spatial exactgrasp_fast exactgrasp_fuzz
                        exactgrasp_exact exactgrasp_warnings)
endforeach()
