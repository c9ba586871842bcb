cmake_minimum_required(VERSION 3.25)
project(exactgrasp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(EXACTGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(CGAL 5.5 REQUIRED)
# Distinct prefixes: CGAL's own FindGMP/FindMPFR use GMP_* and MPFR_* variables.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EG_GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
pkg_check_modules(EG_MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(doctest 2.4 REQUIRED)

# Warnings are errors for everything this project compiles.
add_library(exactgrasp_warnings INTERFACE)
target_compile_options(exactgrasp_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(EXACTGRASP_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized reports false positives inside <regex> and <functional> once the
  # sanitizers instrument them (the warning is documented to be unreliable); keep it off there only.
  target_compile_options(exactgrasp_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(exactgrasp_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(exact)
add_subdirectory(fast)
add_subdirectory(verify)
add_subdirectory(proofcheck)
add_subdirectory(fuzz)
add_subdirectory(cli)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
