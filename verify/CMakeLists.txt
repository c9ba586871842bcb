# verify/: grasp lists, certificate I/O, the independent certificate checker, and the diff
# of a reported grasp set against the exact truth.
file(GLOB verify_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(exactgrasp_verify ${verify_sources})
exactgrasp_library(exactgrasp_verify verify)
target_link_libraries(exactgrasp_verify
  PUBLIC exactgrasp_exact
  PRIVATE exactgrasp_proofcheck
  PRIVATE nlohmann_json::nlohmann_json)
