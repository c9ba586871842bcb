# ctest: builds tests/consumer against exactgrasp and runs it (docs/library.md).
#   cmake -DMODE=find_package|add_subdirectory -DSOURCE=<repo> -DBUILD=<exactgrasp build dir>
#         -DWORK=<scratch dir> -DGENERATOR=<generator> -DCXX=<compiler> [-DPYTHON_DIR=<rel dir>]
#         [-DPYTHON=<python3>] -P run.cmake
# find_package: `cmake --install BUILD --prefix WORK/prefix`, checks the installed tree, then
# configures the consumer with CMAKE_PREFIX_PATH=WORK/prefix. add_subdirectory: the consumer
# includes SOURCE itself. Either way the consumer's example program (the ```cpp block of
# docs/library.md) must print the ```text block that follows it, sloppy.cpp must build, and
# exact_only.cpp must build against exactgrasp::exact alone.
cmake_minimum_required(VERSION 3.25)
foreach(v MODE SOURCE BUILD WORK GENERATOR CXX)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run.cmake: -D${v}=... is required")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

# The text of the first block opened by `fence` in `text`, and the text after that block.
function(fenced_block text fence out rest_out)
  string(FIND "${text}" "${fence}\n" a)
  if(a EQUAL -1)
    message(FATAL_ERROR "docs/library.md: no ${fence} block where expected")
  endif()
  string(LENGTH "${fence}\n" skip)
  math(EXPR a "${a} + ${skip}")
  string(SUBSTRING "${text}" ${a} -1 rest)
  string(FIND "${rest}" "```\n" b)
  string(SUBSTRING "${rest}" 0 ${b} block)
  string(SUBSTRING "${rest}" ${b} -1 rest)
  set(${out} "${block}" PARENT_SCOPE)
  set(${rest_out} "${rest}" PARENT_SCOPE)
endfunction()

# The example and its expected output (the ```text block after it), from the documentation.
file(READ ${SOURCE}/docs/library.md doc)
fenced_block("${doc}" "```cpp" example rest)
fenced_block("${rest}" "```text" expected rest)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/example.cpp "${example}")

set(args -DCONSUMER_MODE=${MODE} -DCONSUMER_EXAMPLE=${WORK}/example.cpp -DCMAKE_CXX_COMPILER=${CXX})
if(DEFINED ENV{CMAKE_CXX_COMPILER_LAUNCHER})
  list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=$ENV{CMAKE_CXX_COMPILER_LAUNCHER})
endif()
if(MODE STREQUAL "find_package")
  list(APPEND args -DCMAKE_BUILD_TYPE=Release)
  set(prefix ${WORK}/prefix)
  run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
  foreach(f bin/exactgrasp include/exactgrasp/exactgrasp.hpp include/exactgrasp/exact/engine.hpp
            include/exactgrasp/engine/engine.hpp include/exactgrasp/engine/case_c_cones.hpp
            lib/libexactgrasp_exact.a lib/libexactgrasp_api.a lib/cmake/exactgrasp/exactgrasp-config.cmake
            lib/cmake/exactgrasp/exactgrasp-config-version.cmake lib/cmake/exactgrasp/exactgrasp-targets.cmake)
    if(NOT EXISTS ${prefix}/${f})
      message(FATAL_ERROR "cmake --install did not install ${f}")
    endif()
  endforeach()
  run("installed exactgrasp --version" ${prefix}/bin/exactgrasp --version)
  if(NOT run_output STREQUAL "exactgrasp 0.1.0\n")
    message(FATAL_ERROR "installed bin/exactgrasp --version printed '${run_output}'")
  endif()
  if(DEFINED PYTHON_DIR AND NOT PYTHON_DIR STREQUAL "")
    # The module where the interpreter looks for PREFIX = /usr/local (here: PYTHONPATH to it).
    file(WRITE ${WORK}/import.py [=[
import os
import exactgrasp
print(os.path.dirname(exactgrasp.__file__))
print(len(exactgrasp.fc_pairs(exactgrasp.parse("0 0 1 0 1\n1 0 -1 0 1\n"))))
]=])
    run("import the installed Python module" ${CMAKE_COMMAND} -E chdir ${WORK} ${CMAKE_COMMAND} -E env
        PYTHONPATH=${prefix}/${PYTHON_DIR} ${PYTHON} ${WORK}/import.py)
    if(NOT run_output STREQUAL "${prefix}/${PYTHON_DIR}/exactgrasp\n1\n")
      message(FATAL_ERROR "the installed Python module: '${run_output}'")
    endif()
    # With the default prefix the module needs no PYTHONPATH: PREFIX/PYTHON_DIR for PREFIX =
    # /usr/local is on the interpreter's own path.
    run("the interpreter's path" ${CMAKE_COMMAND} -E env --unset=PYTHONPATH ${PYTHON} -c
        "print('/usr/local/${PYTHON_DIR}' in __import__('sys').path)")  # no ';': run() takes a list
    if(NOT run_output STREQUAL "True\n")
      message(FATAL_ERROR "cmake --install --prefix /usr/local would put the module in /usr/local/${PYTHON_DIR}, "
                          "which ${PYTHON} does not search")
    endif()
  endif()
  list(APPEND args -DCMAKE_PREFIX_PATH=${prefix})
else()
  # No build type: the compiler's defaults (-O0, no -g), the cheapest build of exactgrasp's sources.
  list(APPEND args -DEXACTGRASP_SOURCE_DIR=${SOURCE} -DCMAKE_BUILD_TYPE=)
endif()
run("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE}/tests/consumer -B ${WORK}/build -G ${GENERATOR} ${args})
run("build the consumer" ${CMAKE_COMMAND} --build ${WORK}/build --parallel 2)
run("run the example" ${WORK}/build/example)
if(NOT run_output STREQUAL expected)
  message(FATAL_ERROR "the example of docs/library.md printed\n${run_output}\ninstead of\n${expected}")
endif()
run("run sloppy" ${WORK}/build/sloppy)
if(NOT run_output STREQUAL "sloppy: 1 FC pair, 0 fast triples, 1 true pair, scaled 7, rng 1\n")
  message(FATAL_ERROR "sloppy printed '${run_output}'")
endif()
run("run exact_only" ${WORK}/build/exact_only)
if(NOT run_output STREQUAL "exact_only: 1 FC pair, 1 FC triple, brute 1\n")
  message(FATAL_ERROR "exact_only printed '${run_output}'")
endif()
message(STATUS "consumer (${MODE}): built and ran; the example printed what docs/library.md says")
