# libFuzzer harnesses (clang only), built when EXACTGRASP_LIBFUZZER=ON (docs/fuzzing.md).
# scripts/libfuzzer.sh SECONDS configures build-libfuzzer/, builds the three and runs each for
# SECONDS, seeded from tests/data and tests/regression (CI: .ci/run, 25 s each).
# The libraries the harnesses exercise are instrumented for coverage (fuzzer-no-link) and built
# with AddressSanitizer and UndefinedBehaviorSanitizer, so coverage guides the search through the
# readers and the engines, and any memory error or UB is a crash.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EXACTGRASP_LIBFUZZER=ON needs clang: configure with CC=clang-14 CXX=clang++-14")
endif()
set(eg_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
foreach(lib exactgrasp_exact exactgrasp_fast exactgrasp_verify exactgrasp_fuzz)
  target_compile_options(${lib} PRIVATE ${eg_fuzz_flags})
endforeach()
foreach(h readers engines proofs)
  add_executable(libfuzzer_${h} libfuzzer_${h}.cpp)
  target_link_libraries(libfuzzer_${h} PRIVATE exactgrasp_verify exactgrasp_fast exactgrasp_fuzz exactgrasp_exact
                        exactgrasp_warnings)
  target_compile_options(libfuzzer_${h} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(libfuzzer_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
