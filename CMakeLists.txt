cmake_minimum_required(VERSION 3.25)
project(exactgrasp VERSION 0.1.0 LANGUAGES CXX)

# Directory-scoped defaults for this project's own targets; a consumer gets C++20 from the
# targets' PUBLIC cxx_std_20 compile feature, not from these variables (docs/library.md).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries also go into the Python module (a shared object) and into consumers' shared
# libraries: position-independent code.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(EXACTGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The engine's expensive postconditions (engine/expensive_checks.hpp): this project's code only,
# through exactgrasp_warnings below; on in the sanitizer preset.
option(EXACTGRASP_EXPENSIVE_CHECKS "Check the engine's expensive postconditions (abort when one fails)" OFF)
# Tests, benchmarks and doctest only for this project's own builds, not for a consumer's
# add_subdirectory (unless asked for).
option(EXACTGRASP_BUILD_TESTS "Build the test suite and the benchmarks" ${PROJECT_IS_TOP_LEVEL})
# The benchmarks are measured in Release builds only (docs/benchmarks.md); the sanitizer build
# leaves them out, which keeps CI's ASan stage to what it runs.
if(EXACTGRASP_SANITIZE)
  set(_exactgrasp_bench_default OFF)
else()
  set(_exactgrasp_bench_default ON)
endif()
option(EXACTGRASP_BUILD_BENCH "Build the benchmarks (with the tests)" ${_exactgrasp_bench_default})
option(EXACTGRASP_INSTALL "Generate the install rules and the CMake package" ${PROJECT_IS_TOP_LEVEL})
# The Python module needs pybind11 and a Python interpreter with its headers; ASan cannot be
# loaded into an uninstrumented python3, so the sanitizer build leaves the module out.
if(PROJECT_IS_TOP_LEVEL AND NOT EXACTGRASP_SANITIZE)
  set(_exactgrasp_python_default ON)
else()
  set(_exactgrasp_python_default OFF)
endif()
option(EXACTGRASP_BUILD_PYTHON "Build the Python module (pybind11)" ${_exactgrasp_python_default})

find_package(CGAL 5.5 REQUIRED)
# Distinct prefixes: CGAL's own FindGMP/FindMPFR use GMP_* and MPFR_* variables.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EG_GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
pkg_check_modules(EG_MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)

# Warnings are errors for everything this project compiles, and for nothing else: the libraries
# link this target PRIVATE and only in the build tree ($<BUILD_INTERFACE:...>), so neither an
# installed package nor an add_subdirectory consumer sees these flags.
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

if(EXACTGRASP_EXPENSIVE_CHECKS)
  target_compile_definitions(exactgrasp_warnings INTERFACE EXACTGRASP_EXPENSIVE_CHECKS)
endif()

include(cmake/exactgrasp_library.cmake)
add_subdirectory(engine)
add_subdirectory(exact)
add_subdirectory(fast)
add_subdirectory(verify)
add_subdirectory(spatial)
add_subdirectory(proofcheck)
add_subdirectory(fuzz)
add_subdirectory(api)
add_subdirectory(cli)
if(EXACTGRASP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(EXACTGRASP_INSTALL)
  include(cmake/exactgrasp_install.cmake)
endif()

if(EXACTGRASP_BUILD_TESTS)
  find_package(doctest 2.4 REQUIRED)
  if(EXACTGRASP_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()
