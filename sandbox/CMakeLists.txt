# The sandbox program: command line, file I/O, and (later) the renderer and panels.
add_executable(sandbox
  main.cpp
  CommandError.cpp
  OutputFile.cpp
  SceneCatalog.cpp
  RunCommand.cpp
  StateWriter.cpp
  MetricsWriter.cpp
)
target_compile_definitions(sandbox PRIVATE TETHER_ASSET_DIR="${TETHER_ASSET_DIR}")
target_include_directories(sandbox PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sandbox PRIVATE tether_scene CLI11::CLI11 tether_warnings)
