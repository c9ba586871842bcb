# One doctest executable per area; each is one ctest test.
add_library(exactgrasp_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(exactgrasp_doctest_main PUBLIC doctest::doctest exactgrasp_warnings)

function(exactgrasp_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:exactgrasp_doctest_main>)
  target_link_libraries(${name} PRIVATE doctest::doctest exactgrasp_api exactgrasp_verify exactgrasp_spatial exactgrasp_exact
                        exactgrasp_fast exactgrasp_fuzz exactgrasp_warnings)
  target_compile_definitions(${name} PRIVATE EXACTGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             EXACTGRASP_BINARY="$<TARGET_FILE:exactgrasp>")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS test_sources)
  get_filename_component(stem ${src} NAME_WE)
  exactgrasp_test(${stem} ${src})
endforeach()

# The browser test exits 77 when no chromium is installed (scripts/setup.sh installs it).
set_tests_properties(test_html_report PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240)  # 20 browser runs
# The standalone proof checker: its test runs it, and it must link GMP and the C library only.
target_compile_definitions(test_proof PRIVATE EXACTGRASP_CHECK_BINARY="$<TARGET_FILE:exactgrasp-check>")
target_compile_definitions(test_spatial_cli PRIVATE EXACTGRASP_CHECK_BINARY="$<TARGET_FILE:exactgrasp-check>")
add_dependencies(test_spatial_cli exactgrasp exactgrasp-check)
target_link_libraries(test_proof PRIVATE exactgrasp_proofcheck)
target_link_libraries(test_quality_cert PRIVATE exactgrasp_proofcheck)
target_compile_definitions(test_quality_cert PRIVATE EXACTGRASP_CHECK_BINARY="$<TARGET_FILE:exactgrasp-check>")
add_dependencies(test_quality_cert exactgrasp exactgrasp-check)
add_dependencies(test_proof exactgrasp exactgrasp-check)
add_test(NAME proofcheck_links_gmp_only
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:exactgrasp-check> -DSANITIZE=${EXACTGRASP_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/proofcheck_deps.cmake)
# engine/ on the standard library alone (docs/engine.md): no engine header reaches GMP, CGAL, Eigen,
# MPFR, Boost or nlohmann, each compiles alone, and the engine on an integer kernel builds with
# engine/include only and equals the brute force.
add_test(NAME engine_std_only
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/engine_std_only
                 -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_std_only.cmake)
set_tests_properties(engine_std_only PROPERTIES TIMEOUT 600)
# The library as a consumer sees it (docs/library.md): installed and found with find_package, and
# included with add_subdirectory by a sloppy C++17 project; both build and run docs/library.md's
# example. Not in the sanitizer build (its libraries need -fsanitize at the consumer's link).
if(NOT EXACTGRASP_SANITIZE)
  foreach(mode find_package add_subdirectory)
    add_test(NAME consumer_${mode}
             COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode} -DGENERATOR=${CMAKE_GENERATOR}
                     -DCXX=${CMAKE_CXX_COMPILER} "-DPYTHON_DIR=${EXACTGRASP_PYTHON_INSTALL_DIR}"
                     "-DPYTHON=${Python3_EXECUTABLE}" -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  endforeach()
endif()

# The Python module's pytest suite (docs/python.md), against the CLI on the regression corpus.
if(EXACTGRASP_BUILD_PYTHON)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${EXACTGRASP_PYTHON_DIR};EXACTGRASP_BINARY=$<TARGET_FILE:exactgrasp>;EXACTGRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
# The mutation campaign against both proof checkers (scripts/mutate_proofs.py, docs/verify.md
# "Tamper evidence"): first its self-test (the judge must flag every false acceptance of a checker
# that says yes to everything), then 20 s of tampered proofs, contact sets, grasp lists and claims
# (5 s under the sanitizers, after the same self-test, which is most of that run's time).
# Fails on any false acceptance, a wrong `about` line, exit 3, a signal or a timeout.
if(EXACTGRASP_SANITIZE)
  set(mutate_seconds 5)
else()
  set(mutate_seconds 20)
endif()
add_test(NAME mutate_proofs_smoke
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/mutate_proofs.py --seconds ${mutate_seconds} --seed 1
                 --bin-dir $<TARGET_FILE_DIR:exactgrasp> --out ${CMAKE_CURRENT_BINARY_DIR}/mutate_proofs_smoke)
set_tests_properties(mutate_proofs_smoke PROPERTIES TIMEOUT 600)

# The live SLURM test (docs/cluster.md): a one-node cluster (contrib/slurm/cluster.sh, Debian's
# slurm-wlm and munge from scripts/setup.sh) runs the shipped sbatch scripts as real array jobs:
# enumerate shards, proof parts + merge, a fuzz campaign with a requeued task. Not under the
# sanitizers (the CMakePresets' sanitize and tsan presets leave it out): it tests the scripts.
add_test(NAME slurm_live
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/run.sh $<TARGET_FILE:exactgrasp> $<TARGET_FILE:exactgrasp-check>)
set_tests_properties(slurm_live PROPERTIES TIMEOUT 900)

# The frozen suite's proofs through the standalone checker (docs/suite.md): every case's triple
# and pair proof accepted by exactgrasp-check with the case's list, about the case's contact text
# (every 10th case in the sanitizer build).
if(EXACTGRASP_SANITIZE)
  set(suite_proof_step 10)
else()
  set(suite_proof_step 1)
endif()
add_test(NAME suite_proofs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/suite/check_proofs.sh $<TARGET_FILE:exactgrasp-check>
                 ${PROJECT_SOURCE_DIR}/suite/v1 ${suite_proof_step})
set_tests_properties(suite_proofs PROPERTIES TIMEOUT 600)
add_dependencies(test_suite exactgrasp exactgrasp-check)
# The float peers as an outside command, for the scorecards of docs/suite.md.
add_executable(suite_peer peers/peer_cli.cpp)
target_link_libraries(suite_peer PRIVATE exactgrasp_exact exactgrasp_warnings)
# The adapters of contrib/peers against the real tools, from the checkouts in
# $EXACTGRASP_PEER_SOURCES (docs/suite.md "Scorecards"); skipped, saying what is missing, without them.
add_test(NAME suite_real_peers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/suite/real_peers.py $<TARGET_FILE:exactgrasp>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/peers)
set_tests_properties(suite_real_peers PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
# The adapters' shared input conversion (contrib/peers/common/peer_input.py), without the tools.
add_test(NAME suite_peer_input
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/suite/test_peer_input.py)
set_tests_properties(suite_peer_input PROPERTIES ENVIRONMENT "EXACTGRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# The long tests first: a clean CI checkout has no CTestCostData.txt, and ctest -j2 would start
# them in declaration order, the longest last (a 130 s tail in the Release stage). The costs are
# the seconds measured on CI's machine kind (docs/reliability.md, "CI length"); a later run's
# measured costs replace them.
set(exactgrasp_test_costs
  # name                       Release  ASan+UBSan
  consumer_add_subdirectory    130      0
  slurm_live                   80       225
  test_quality_cert            12       110
  python_module                31       0
  test_html_report             50       60
  test_cli_quality             35       73
  mutate_proofs_smoke          30       116
  test_quality                 28       97
  test_reliability             28       104
  suite_proofs                 22       22
  test_conditions_exhaustive   17       80
  test_planner_cli             16       39
  test_suite                   14       101
  engine_std_only              13       12
  test_proof                   9        94
  test_cli                     7        93
  test_cli_enumerate           5        81
  test_cli_errors              5        48)
list(LENGTH exactgrasp_test_costs _n)
math(EXPR _last "${_n} - 1")
foreach(_i RANGE 0 ${_last} 3)
  math(EXPR _r "${_i} + 1")
  math(EXPR _s "${_i} + 2")
  list(GET exactgrasp_test_costs ${_i} _name)
  if(EXACTGRASP_SANITIZE)
    list(GET exactgrasp_test_costs ${_s} _cost)
  else()
    list(GET exactgrasp_test_costs ${_r} _cost)
  endif()
  if(TEST ${_name} AND _cost GREATER 0)
    set_tests_properties(${_name} PROPERTIES COST ${_cost})
  endif()
endforeach()
