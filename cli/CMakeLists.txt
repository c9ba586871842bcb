# The exactgrasp command, built at build/exactgrasp.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(exactgrasp ${cli_sources})
target_link_libraries(exactgrasp PRIVATE exactgrasp_verify exactgrasp_spatial exactgrasp_fast exactgrasp_fuzz
                      exactgrasp_exact exactgrasp_proofcheck nlohmann_json::nlohmann_json exactgrasp_warnings)
# suite: the source tree's versions, found when the suite is not installed (docs/suite.md).
target_compile_definitions(exactgrasp PRIVATE EXACTGRASP_SOURCE_SUITE_DIR="${PROJECT_SOURCE_DIR}/suite")
set_target_properties(exactgrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
