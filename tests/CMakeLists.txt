find_package(GTest REQUIRED)
include(GoogleTest)

# A GoogleTest executable over the scene library, registered with CTest test by test.
function(tether_test_suite name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE TETHER_ASSET_DIR="${TETHER_ASSET_DIR}")
  target_link_libraries(${name} PRIVATE tether_scene tether_scene_images GTest::gtest_main tether_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Physics: analytic references, conservation laws, finite differences.
tether_test_suite(physics_tests
  physics/JacobianTest.cpp
  physics/ShapeInertiaTest.cpp
  physics/PendulumTest.cpp
  physics/CatenaryTest.cpp
  physics/RopeTest.cpp
  physics/MomentumTest.cpp
  physics/PlanarTest.cpp
  physics/WarmStartTest.cpp
  physics/DeterminismTest.cpp
  physics/BaumgarteTest.cpp
  physics/ReferenceLoopTest.cpp
  physics/HardCasesTest.cpp
  physics/TraceTest.cpp
  physics/SolverFamilyTest.cpp
  physics/AvbdTest.cpp
  physics/JointTest.cpp
  physics/ContactTest.cpp
  physics/NinjaRopeTest.cpp
  physics/MarchingSquaresTest.cpp
  physics/TerrainTest.cpp
  physics/GrabTest.cpp
  physics/HistoryTest.cpp
  physics/FinalStatesTest.cpp
  physics/DirectSolverTest.cpp
  physics/RowColouringTest.cpp
  physics/StabilityTest.cpp
  physics/BreakableTest.cpp
  physics/RowBlocksTest.cpp
  physics/SoftStepOrderTest.cpp
)
target_compile_definitions(physics_tests PRIVATE TETHER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Scene files: what loads, and the message for everything that must not.
tether_test_suite(scene_tests
  scene/SceneLoaderTest.cpp
  scene/SceneErrorTest.cpp
  scene/BuiltinScenesTest.cpp
  scene/FuzzRegressionTest.cpp
  scene/TerrainSceneTest.cpp
)
target_compile_definitions(scene_tests PRIVATE TETHER_FUZZ_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz_regressions")

# The program as a user runs it: exit status, one-line messages, no half-written output.
add_executable(cli_tests cli/CliTest.cpp cli/BenchTest.cpp cli/FaultTest.cpp cli/CommandLineFuzzTest.cpp)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(cli_tests PRIVATE
  SANDBOX_EXECUTABLE="$<TARGET_FILE:sandbox>"
  BAD_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenes")
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main tether_warnings)
add_dependencies(cli_tests sandbox)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# The sandbox's parts without a window: what its writers make of a world (trace, state).
add_executable(sandbox_tests sandbox/GrabOutputTest.cpp sandbox/SolverBoundsTest.cpp)
target_include_directories(sandbox_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(sandbox_tests PRIVATE TETHER_ASSET_DIR="${TETHER_ASSET_DIR}" TETHER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(sandbox_tests PRIVATE tether_sandbox GTest::gtest_main tether_warnings)
gtest_discover_tests(sandbox_tests DISCOVERY_TIMEOUT 60)

# Rendering: golden images, blank frames, the window path against the off-screen path.
add_executable(render_tests render/RenderTest.cpp render/WindowLayoutTest.cpp render/WindowTest.cpp
  render/OverlayPlacementTest.cpp render/LegendTest.cpp render/TiledFrameTest.cpp render/RunFramingTest.cpp)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(render_tests PRIVATE
  TETHER_ASSET_DIR="${TETHER_ASSET_DIR}"
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SANDBOX_EXECUTABLE="$<TARGET_FILE:sandbox>")
target_link_libraries(render_tests PRIVATE tether_sandbox GTest::gtest_main tether_warnings)
add_dependencies(render_tests sandbox)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# The whole suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer.
if(TETHER_SANITIZER_SUITE AND NOT TETHER_SANITIZE)
  add_test(NAME sanitizers_asan_ubsan
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
      -DBINARY_DIR=${CMAKE_BINARY_DIR}/sanitize
      -DWERROR=${TETHER_WERROR}
      -DSUPPRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.txt
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunSanitizerSuite.cmake)
  # The longest test: started first, so that the rest run beside it.
  set_tests_properties(sanitizers_asan_ubsan PROPERTIES TIMEOUT 1500 COST 100000)
endif()

# The scene loader fuzzed for a bounded time (clang's libFuzzer, with ASan and UBSan), in
# its own build folder; TETHER_FUZZ_SECONDS longer by hand.
find_program(TETHER_CLANG NAMES clang++-14 clang++)
set(TETHER_FUZZ_SECONDS 30 CACHE STRING "How long the test suite fuzzes the scene loader")
if(TETHER_CLANG AND NOT TETHER_SANITIZE)
  add_test(NAME fuzz_scene_loader
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
      -DBINARY_DIR=${CMAKE_BINARY_DIR}/fuzz
      -DCLANG=${TETHER_CLANG}
      -DSECONDS=${TETHER_FUZZ_SECONDS}
      -DWERROR=${TETHER_WERROR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake)
  set_tests_properties(fuzz_scene_loader PROPERTIES TIMEOUT 900 COST 50000)
endif()

# Micro-benchmarks (built, not run by ctest; the sanitizer suite leaves them out).
option(TETHER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
find_package(benchmark QUIET)
if(benchmark_FOUND AND TETHER_BUILD_BENCHMARKS)
  add_executable(step_bench bench/StepBench.cpp)
  target_include_directories(step_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(step_bench PRIVATE tether_physics benchmark::benchmark tether_warnings)
  add_executable(solver_kernel_bench bench/SolverKernelBench.cpp)
  target_include_directories(solver_kernel_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(solver_kernel_bench PRIVATE tether_physics benchmark::benchmark tether_warnings)
  add_executable(render_bench bench/RenderBench.cpp)
  target_include_directories(render_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(render_bench PRIVATE tether_sandbox benchmark::benchmark tether_warnings)
endif()

# Python: the module against the command line's own output files (state, trace, PNG,
# messages), and the notebook in examples/ executed cell by cell. One CTest test per
# file of tests/python, run by the interpreter the module was built for.
if(TARGET tether_python)
  execute_process(COMMAND ${TETHER_PYTHON_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE pytest_result OUTPUT_QUIET ERROR_QUIET)
  if(pytest_result EQUAL 0)
    file(GLOB python_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test_file ${python_test_files})
      get_filename_component(test_name ${test_file} NAME_WE)
      string(REGEX REPLACE "^test_" "python_" test_name ${test_name})
      add_test(NAME ${test_name}
        COMMAND ${TETHER_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
      set_tests_properties(${test_name} PROPERTIES
        TIMEOUT 300
        ENVIRONMENT "PYTHONPATH=${TETHER_PYTHON_MODULE_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;SANDBOX_EXECUTABLE=$<TARGET_FILE:sandbox>;JUPYTER_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/jupyter_runtime;IPYTHONDIR=${CMAKE_CURRENT_BINARY_DIR}/ipython")
    endforeach()
  else()
    message(STATUS "Python tests: not run, pytest missing for ${TETHER_PYTHON_EXECUTABLE} (python3-pytest)")
  endif()
endif()
