cmake_minimum_required(VERSION 3.22)
project(Tether VERSION 0.1.0 LANGUAGES C CXX)

# Release unless the caller chose otherwise: students time this code.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Position-independent code everywhere, so the same libraries link into the program and
# into the Python module (a shared object); the program and Python then run one build of
# the physics, bit for bit.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings are errors in CI (the CI environment sets CI=true).
if(DEFINED ENV{CI})
  set(tether_werror_default ON)
else()
  set(tether_werror_default OFF)
endif()
option(TETHER_WERROR "Treat compiler warnings as errors" ${tether_werror_default})
# CI builds from nothing every time, so it compiles the sources eight to a unit (a unity
# build: 3 minutes instead of 8 on two cores, most of it parsing Eigen, JSON and CLI11
# once per unit instead of once per file). Everywhere else each file is compiled on its
# own, as a student editing one file wants, and which also catches a missing include.
if(DEFINED ENV{CI} AND NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
option(TETHER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TETHER_SANITIZER_SUITE "Add a test that builds and runs the suite under ASan+UBSan" ON)
option(TETHER_BUILD_TESTS "Build the test suite" ON)
option(TETHER_PYTHON "Build the Python module (needs pybind11 and numpy; off when they are missing)" ON)
# The scene loader's libFuzzer target alone (with clang; tests/RunFuzzer.cmake sets this).
option(TETHER_FUZZ "Build only the physics library and the scene loader's fuzz target" OFF)

add_library(tether_warnings INTERFACE)
target_compile_options(tether_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(TETHER_WERROR)
  target_compile_options(tether_warnings INTERFACE -Werror)
endif()
# In a unity build a .cpp file is no longer the main file of its unit, and GCC warns of
# every class there with a member of an anonymous-namespace type (-Wsubobject-linkage):
# true of the unit, not of the code.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(tether_warnings INTERFACE -Wno-subobject-linkage)
endif()
# GCC 12 reports -Wrestrict on std::string concatenation at -O2 where there is no
# overlap (GCC bug 105329); the warning is noise there, so only that compiler skips it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(tether_warnings INTERFACE -Wno-restrict)
endif()
if(TETHER_SANITIZE OR TETHER_FUZZ)
  target_compile_options(tether_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tether_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(TETHER_FUZZ)  # coverage for the fuzzer in every library, not only the target
  target_compile_options(tether_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# Where the built-in scenes live; the sandbox also honours $TETHER_ASSETS.
set(TETHER_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(physics)
if(TETHER_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(sandbox)
if(TETHER_PYTHON)
  add_subdirectory(python)
endif()

if(TETHER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
