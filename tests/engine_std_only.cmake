# ctest engine_std_only: engine/ is header-only on the standard library (docs/engine.md). Fails if
#  - any engine/ header, alone (a part file: through engine.hpp, which must include it), reaches a
#    header of GMP, CGAL, Eigen, MPFR, Boost or nlohmann (the compiler's own dependency list, -M),
#    or does not compile alone with the engine's include path only;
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
file(READ ${inc}/exactgrasp/engine/engine.hpp engine_text)
file(MAKE_DIRECTORY ${WORK})
set(forbidden "(gmp|CGAL|[Ee]igen|mpfr|boost|nlohmann)")
foreach(h IN LISTS headers)
  get_filename_component(name ${h} NAME)
  file(READ ${h} text)
  string(FIND "${text}" "#ifndef EXACTGRASP_ENGINE_PART" part)
  if(NOT part EQUAL -1)
    string(FIND "${engine_text}" "#include \"exactgrasp/engine/${name}\"" included)
    if(included EQUAL -1)
      message(FATAL_ERROR "${name} is a part of Engine<K> that engine.hpp does not include")
    endif()
    continue()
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
