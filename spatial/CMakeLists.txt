# spatial/: spatial contacts (3-D positions, friction pyramids, soft fingers), their wrenches in
# R^6, and the dimension-generic exact force-closure test with certificates (docs/spatial.md).
file(GLOB spatial_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(exactgrasp_spatial ${spatial_sources})
exactgrasp_library(exactgrasp_spatial spatial)
target_link_libraries(exactgrasp_spatial PUBLIC exactgrasp_exact PRIVATE PkgConfig::EG_MPFR)
