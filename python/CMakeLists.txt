# The Python module `tether` (pybind11 and numpy), built for Debian's Python 3 unless
# Python3_EXECUTABLE says otherwise: build/python/tether.cpython-*.so, imported with
#   PYTHONPATH=build/python /usr/bin/python3 -c "import tether"
# Optional: without pybind11 or numpy, configure says so and everything else builds.

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)

set(tether_numpy_found FALSE)
if(Python3_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy"
                  RESULT_VARIABLE numpy_result OUTPUT_QUIET ERROR_QUIET)
  if(numpy_result EQUAL 0)
    set(tether_numpy_found TRUE)
  endif()
endif()

if(NOT Python3_FOUND OR NOT pybind11_FOUND OR NOT tether_numpy_found)
  set(missing "")
  if(NOT Python3_FOUND)
    list(APPEND missing "Python 3 with its headers (python3-dev)")
  endif()
  if(NOT pybind11_FOUND)
    list(APPEND missing "pybind11 (pybind11-dev)")
  endif()
  if(Python3_FOUND AND NOT tether_numpy_found)
    list(APPEND missing "numpy for ${Python3_EXECUTABLE} (python3-numpy)")
  endif()
  list(JOIN missing ", " missing_text)
  message(STATUS "Python module: not built, missing ${missing_text} (.ci/install-deps installs them)")
  return()
endif()

message(STATUS "Python module: built for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

pybind11_add_module(tether_python NO_EXTRAS
  TetherModule.cpp
  PythonWorld.cpp
  LoadOptions.cpp
  ColumnTable.cpp
)
set_target_properties(tether_python PROPERTIES
  OUTPUT_NAME tether
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_definitions(tether_python PRIVATE TETHER_VERSION="${PROJECT_VERSION}")
target_link_libraries(tether_python PRIVATE tether_sandbox tether_warnings)

# For the tests: the interpreter and where the module is.
set(TETHER_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(TETHER_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
