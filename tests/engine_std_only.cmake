# ctest engine_std_only: engine/ is header-only on the standard library (docs/engine.md). Fails if
#  - any engine/ header, alone, reaches a header of GMP, CGAL, Eigen, MPFR, Boost or nlohmann (the
#    compiler's own dependency list, -M), or does not compile alone with the engine's include path
#    only (every part of the engine is a class of its own: none is a piece of another's body);
#  - engine.hpp (the composition) is over 250 lines, or any engine/ header over 400;
#  - the engine, instantiated with a kernel of 64-bit integers (engine_std_only/main.cpp), does not
#    build with that include path alone, link with nothing but the C++ runtime, and report the
#    brute force's FC triples on random small integer contact sets.
# Variables: SOURCE (the project), WORK (a scratch folder), CXX.
set(inc ${SOURCE}/engine/include)
file(GLOB headers ${inc}/exactgrasp/engine/*.hpp)
list(LENGTH headers count)
if(count LESS 10 OR NOT EXISTS ${inc}/exactgrasp/engine/engine.hpp)
  message(FATAL_ERROR "engine/include/exactgrasp/engine holds ${count} headers, not the engine: the test would be vacuous")
endif()
file(MAKE_DIRECTORY ${WORK})
set(forbidden "(gmp|CGAL|[Ee]igen|mpfr|boost|nlohmann)")
foreach(h IN LISTS headers)
  get_filename_component(name ${h} NAME)
  file(READ ${h} text)
  string(REGEX REPLACE "[^\n]" "" newlines "${text}")
  string(LENGTH "${newlines}" nlines)
  set(limit 400)
  if(name STREQUAL "engine.hpp")
    set(limit 250)
  endif()
  if(nlines GREATER limit)
    message(FATAL_ERROR "${name} has ${nlines} lines, over ${limit} (docs/engine.md \"Where things are\")")
  endif()
  set(tu ${WORK}/alone_${name}.cpp)
  file(WRITE ${tu} "#include \"exactgrasp/engine/${name}\"\n")
  execute_process(COMMAND ${CXX} -std=c++20 -fsyntax-only -Wall -Wextra -Wconversion -Wno-sign-conversion -Werror
                          -I ${inc} ${tu}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} does not compile alone with the engine's include path only:\n${err}")
  endif()
  execute_process(COMMAND ${CXX} -std=c++20 -M -I ${inc} ${tu} RESULT_VARIABLE rc OUTPUT_VARIABLE deps)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${CXX} -M ${name} failed")
  endif()
  string(REGEX MATCH "[^ \\\n]*${forbidden}[^ \\\n]*" bad "${deps}")
  if(bad)
    message(FATAL_ERROR "${name} reaches ${bad}: engine/ headers may include the standard library only")
  endif()
endforeach()
# The engine on an integer kernel, built and linked with the engine's include path alone.
execute_process(COMMAND ${CXX} -std=c++20 -O1 -Wall -Wextra -Wconversion -Wno-sign-conversion -Werror -I ${inc}
                        ${SOURCE}/tests/engine_std_only/main.cpp -o ${WORK}/engine_std_only
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the engine on an integer kernel does not build with engine/include alone:\n${err}")
endif()
execute_process(COMMAND ${WORK}/engine_std_only RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "engine_std_only failed (${rc}):\n${out}${err}")
endif()
message(STATUS "${count} engine headers on the standard library; ${out}")
