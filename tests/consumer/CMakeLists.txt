# A small consumer project of exactgrasp, built by tests/consumer/run.cmake (ctest:
# consumer_find_package, consumer_add_subdirectory). It is deliberately sloppy: C++17 with GNU
# extensions as its own default, no warning policy, and code (sloppy.cpp) that exactgrasp's own
# -Werror -Wconversion -Wshadow flags would reject. It builds only if exactgrasp's targets bring
# C++20 with them and keep their warnings to themselves.
cmake_minimum_required(VERSION 3.25)
project(exactgrasp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_EXTENSIONS ON)
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -fno-strict-aliasing -Wno-unused")

if(CONSUMER_MODE STREQUAL "find_package")
  find_package(exactgrasp 0.1 REQUIRED)
elseif(CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory(${EXACTGRASP_SOURCE_DIR} exactgrasp EXCLUDE_FROM_ALL)
  # Not the top-level project: no tests, no benchmarks, no doctest, no Python module.
  foreach(t test_engine bench_engine exactgrasp_doctest_main exactgrasp_python)
    if(TARGET ${t})
      message(FATAL_ERROR "exactgrasp defined '${t}' although it is not the top-level project")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "CONSUMER_MODE must be find_package or add_subdirectory")
endif()

add_executable(example ${CONSUMER_EXAMPLE})  # docs/library.md's example, extracted by run.cmake
target_link_libraries(example PRIVATE exactgrasp::exactgrasp)
add_executable(sloppy sloppy.cpp)
target_link_libraries(sloppy PRIVATE exactgrasp::exact exactgrasp::verify exactgrasp::fast exactgrasp::fuzz)
add_executable(exact_only exact_only.cpp)  # the exact library alone, every one of its headers
target_link_libraries(exact_only PRIVATE exactgrasp::exact)
