# Configures, builds and runs the test suite with ASan + UBSan in its own build folder.
# Any sanitizer report fails the run (-fno-sanitize-recover=all, halt_on_error).
set(ENV{ASAN_OPTIONS} "detect_leaks=1:halt_on_error=1:abort_on_error=1")
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1")
set(ENV{LSAN_OPTIONS} "suppressions=${SUPPRESSIONS}:print_suppressions=0")

function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "sanitizer suite: '${ARGN}' failed (${result})")
  endif()
endfunction()

# Without the Python module: an ASan-built extension cannot load into an uninstrumented
# Python interpreter. A unity build (sources compiled eight to a unit): this build is
# always made from nothing, and it halves the time the headers take (Eigen, JSON, CLI11);
# the project's own build compiles every file on its own, so a file missing an include
# is still caught there.
run_step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR}
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" -DTETHER_SANITIZE=ON -DTETHER_SANITIZER_SUITE=OFF -DTETHER_BUILD_BENCHMARKS=OFF
  -DTETHER_PYTHON=OFF -DCMAKE_UNITY_BUILD=ON
  -DTETHER_WERROR=${WERROR})
run_step(${CMAKE_COMMAND} --build ${BINARY_DIR} -j 2)
# Without SolverBounds (every built-in scene under every solver over its whole run: 80 s
# under ASan, the longest test here): FinalStates runs every scene under every solver too,
# 300 steps, and SolverBounds itself runs in the ordinary build.
run_step(${CMAKE_CTEST_COMMAND} --test-dir ${BINARY_DIR} --output-on-failure -j 2 -E "^SolverBounds[.]")
