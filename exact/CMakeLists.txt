# exact/: the exact-rational contact model, readers, brute-force oracle and certificates,
# and the exact case conditions of the thesis algorithm.
file(GLOB exact_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(exactgrasp_exact ${exact_sources})
exactgrasp_library(exactgrasp_exact exact)
# nlohmann_json is public: explain.hpp and json_exact.hpp name nlohmann::json (a consumer that
# links exactgrasp::exact alone includes them; tests/consumer/exact_only.cpp).
target_link_libraries(exactgrasp_exact
  PUBLIC exactgrasp_engine PkgConfig::EG_GMP PkgConfig::EG_MPFR CGAL::CGAL nlohmann_json::nlohmann_json)
