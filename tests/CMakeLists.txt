# One doctest executable per area; each is one ctest test.
add_library(exactgrasp_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(exactgrasp_doctest_main PUBLIC doctest::doctest exactgrasp_warnings)

function(exactgrasp_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:exactgrasp_doctest_main>)
  target_link_libraries(${name} PRIVATE doctest::doctest exactgrasp_verify exactgrasp_exact
                        exactgrasp_fast exactgrasp_fuzz exactgrasp_warnings)
  target_compile_definitions(${name} PRIVATE EXACTGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             EXACTGRASP_BINARY="$<TARGET_FILE:exactgrasp>")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS test_sources)
  get_filename_component(stem ${src} NAME_WE)
  exactgrasp_test(${stem} ${src})
endforeach()

# The browser test exits 77 when no chromium is installed (scripts/setup.sh installs it).
set_tests_properties(test_html_report PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# The standalone proof checker: its test runs it, and it must link GMP and the C library only.
target_compile_definitions(test_proof PRIVATE EXACTGRASP_CHECK_BINARY="$<TARGET_FILE:exactgrasp-check>")
target_link_libraries(test_proof PRIVATE exactgrasp_proofcheck)
add_dependencies(test_proof exactgrasp exactgrasp-check)
add_test(NAME proofcheck_links_gmp_only
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:exactgrasp-check> -DSANITIZE=${EXACTGRASP_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/proofcheck_deps.cmake)
