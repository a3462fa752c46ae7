# Builds the scene loader's libFuzzer target with clang in its own folder and fuzzes it
# for a bounded time, from a corpus of every scene the project ships (built-in, test and
# bad scenes, earlier findings). A finding fails the test and names the input to keep.
function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "fuzzer: '${ARGN}' failed (${result})")
  endif()
endfunction()

# A unity build, as the sanitizer suite's (tests/RunSanitizerSuite.cmake says why).
run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR} -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_CXX_COMPILER=${CLANG} -DTETHER_FUZZ=ON -DCMAKE_UNITY_BUILD=ON -DTETHER_WERROR=${WERROR})
run_step(${CMAKE_COMMAND} --build ${BINARY_DIR} -j 2 --target fuzz_scene_loader)

set(corpus ${BINARY_DIR}/corpus)
file(REMOVE_RECURSE ${corpus})
file(MAKE_DIRECTORY ${corpus})
file(GLOB seeds ${SOURCE_DIR}/assets/scenes/*.json ${SOURCE_DIR}/tests/data/*.json
     ${SOURCE_DIR}/tests/data/bad_scenes/*.json ${SOURCE_DIR}/tests/data/fuzz_regressions/*)
file(COPY ${seeds} DESTINATION ${corpus})
set(ENV{ASAN_OPTIONS} "detect_leaks=1:halt_on_error=1")
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1")
execute_process(
  COMMAND ${BINARY_DIR}/tests/fuzz/fuzz_scene_loader -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
          -max_len=65536 -print_final_stats=1 -artifact_prefix=${BINARY_DIR}/finding- ${corpus}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "fuzzer: a finding (see ${BINARY_DIR}/finding-*): fix it, then keep the input in "
                      "tests/data/fuzz_regressions/")
endif()
