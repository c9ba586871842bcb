# proofcheck/: the standalone proof checker exactgrasp-check (docs/verify.md, "verify without
# trusting exactgrasp"). C and GMP only, on purpose: tests/ fails if it links anything else.
enable_language(C)
pkg_check_modules(EG_GMP_C REQUIRED IMPORTED_TARGET gmp)

# The checks themselves, also used by `exactgrasp check --complete`.
add_library(exactgrasp_proofcheck STATIC check_core.c spatial_core.c quality_core.c sha256.c)
# exactgrasp_verify links it (check --complete), so it goes into the installed package too
# (a static library's private dependency), its headers only in the build tree.
target_include_directories(exactgrasp_proofcheck PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(exactgrasp_proofcheck PUBLIC PkgConfig::EG_GMP_C PRIVATE $<BUILD_INTERFACE:exactgrasp_warnings>)
set_target_properties(exactgrasp_proofcheck PROPERTIES EXPORT_NAME proofcheck)
set_property(GLOBAL APPEND PROPERTY EXACTGRASP_LIBRARIES exactgrasp_proofcheck)
set_target_properties(exactgrasp_proofcheck PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

add_executable(exactgrasp-check main.c)
target_link_libraries(exactgrasp-check PRIVATE exactgrasp_proofcheck exactgrasp_warnings)
set_target_properties(exactgrasp-check PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
