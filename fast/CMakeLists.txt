# fast/: floating-point engines (doubles, Eigen). They decide with doubles; nothing here is trusted.
file(GLOB fast_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(exactgrasp_fast ${fast_sources})
exactgrasp_library(exactgrasp_fast fast)
target_link_libraries(exactgrasp_fast PUBLIC exactgrasp_exact Eigen3::Eigen nlohmann_json::nlohmann_json)
