# The sandbox program: command line, file I/O, the renderer and the panels.

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glfw3 3.3 REQUIRED)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# glad 2 (Debian python3-glad): the OpenGL 3.3 core loader, generated offline from the
# Khronos XML the package ships (--reproducible).
set(glad_dir ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --extensions= --out-path ${glad_dir} c
  COMMENT "Generating the OpenGL 3.3 core loader with glad")
add_library(tether_glad STATIC ${glad_dir}/src/gl.c)
target_include_directories(tether_glad SYSTEM PUBLIC ${glad_dir}/include)
target_link_libraries(tether_glad PUBLIC ${CMAKE_DL_LIBS})

# Dear ImGui's OpenGL3 backend, compiled from Debian's example source against glad: the
# copy prebuilt into libimgui.a loads GL itself, which does not work under OSMesa.
# Linked before libimgui.a, so its symbols are the ones used.
add_library(tether_imgui_opengl3 STATIC /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
target_compile_definitions(tether_imgui_opengl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_include_directories(tether_imgui_opengl3 PRIVATE /usr/include/imgui/backends)
target_compile_options(tether_imgui_opengl3 PRIVATE -include glad/gl.h)
target_link_libraries(tether_imgui_opengl3 PUBLIC tether_glad PkgConfig::IMGUI)

# The GLSL sources in shaders/, embedded in the program.
file(GLOB tether_shader_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag)
set(shader_sources_cpp ${CMAKE_BINARY_DIR}/generated/ShaderSources.cpp)
add_custom_command(
  OUTPUT ${shader_sources_cpp}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders -DOUTPUT=${shader_sources_cpp}
          -P ${CMAKE_SOURCE_DIR}/shaders/EmbedShaders.cmake
  DEPENDS ${tether_shader_files} ${CMAKE_SOURCE_DIR}/shaders/EmbedShaders.cmake
  COMMENT "Embedding shaders/")

# Images in memory and as PNG (stb: libstb holds the implementations, so nothing here
# defines STB_IMAGE_IMPLEMENTATION).
add_library(tether_image STATIC render/Image.cpp)
target_include_directories(tether_image PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tether_image PUBLIC PkgConfig::STB PRIVATE tether_warnings)

# The level images scene files name, read and decoded for the scene loader.
add_library(tether_scene_images STATIC commands/SceneImages.cpp)
target_include_directories(tether_scene_images PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tether_scene_images PUBLIC tether_scene tether_image PRIVATE tether_warnings)

# The renderer: draws a draw list (render/DrawList.h), off-screen or in a window. It
# knows nothing of physics.
add_library(tether_render STATIC
  render/Camera.cpp
  render/FrameLayout.cpp
  render/FrameTarget.cpp
  render/GlLoader.cpp
  render/ImGuiLayer.cpp
  render/Meshes.cpp
  render/OffscreenContext.cpp
  render/OffscreenRenderer.cpp
  render/SceneRenderer.cpp
  render/ShaderProgram.cpp
  render/TextLayer.cpp
  ${shader_sources_cpp}
)
target_include_directories(tether_render PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tether_render
  PUBLIC Eigen3::Eigen tether_glad tether_imgui_opengl3 PkgConfig::IMGUI tether_image
  PRIVATE PkgConfig::OSMESA tether_warnings)

# Everything of the program but main(), so the tests can drive its parts, by role:
#   commands/  the command line (read once into plans) and the commands that carry them out
#   output/    the files a run writes, behind one all-or-nothing commit
#   drawing/   the picture of a world: its draw list, how frames look and are framed
#   panels/    the ImGui panels, and the solver lab that records what the solver panel shows
#   window/    the GLFW window and its input
add_library(tether_sandbox STATIC
  commands/CommandError.cpp
  commands/CommandLine.cpp
  commands/Interruption.cpp
  commands/ListCommand.cpp
  commands/Progress.cpp
  commands/RunCommand.cpp
  commands/SceneCatalog.cpp
  commands/SimulationOptions.cpp
  commands/SnapshotCommand.cpp
  commands/SolverComparison.cpp
  commands/Spelling.cpp
  commands/ViewCommand.cpp
  commands/ViewSession.cpp
  drawing/ConstraintKinds.cpp
  drawing/FrameOptions.cpp
  drawing/FrameView.cpp
  drawing/OffscreenFrames.cpp
  drawing/Picking.cpp
  drawing/SceneDrawing.cpp
  drawing/SolverTiles.cpp
  output/FrameRecorder.cpp
  output/MetricsWriter.cpp
  output/OutputFile.cpp
  output/StateReader.cpp
  output/StateWriter.cpp
  output/TraceLines.cpp
  output/TraceWriter.cpp
  output/VideoEncoder.cpp
  output/WindowRecording.cpp
  panels/ControlPanel.cpp
  panels/HistoryPanel.cpp
  panels/SolverLab.cpp
  panels/SolverPanel.cpp
  panels/TimePlots.cpp
  panels/ViewLayout.cpp
  window/ScriptedInput.cpp
  window/Window.cpp
)
target_compile_definitions(tether_sandbox PRIVATE TETHER_ASSET_DIR="${TETHER_ASSET_DIR}")
target_include_directories(tether_sandbox PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tether_sandbox PUBLIC tether_scene tether_scene_images tether_render CLI11::CLI11 glfw
  PRIVATE tether_warnings)

add_executable(sandbox main.cpp)
target_link_libraries(sandbox PRIVATE tether_sandbox tether_warnings)

# `sandbox bench`: speed against error, with Box2D and Bullet as peers in the same run
# when their Debian packages are installed (libbox2d-dev, libbullet-dev; Bullet's
# double-precision build). Without them the bench runs and says which peers are missing.
find_package(box2d CONFIG QUIET)
find_path(TETHER_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet)
find_library(TETHER_BULLET_DYNAMICS BulletDynamics-float64)
find_library(TETHER_BULLET_COLLISION BulletCollision-float64)
find_library(TETHER_BULLET_LINEAR_MATH LinearMath-float64)

set(plot_script_cpp ${CMAKE_BINARY_DIR}/generated/PlotScript.cpp)
add_custom_command(
  OUTPUT ${plot_script_cpp}
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/bench/plot_bench.py -DOUTPUT=${plot_script_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/EmbedPlotScript.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/plot_bench.py ${CMAKE_CURRENT_SOURCE_DIR}/bench/EmbedPlotScript.cmake
  COMMENT "Embedding the bench's plot script")

add_library(tether_bench STATIC
  bench/BenchCases.cpp
  bench/BenchCommand.cpp
  bench/BenchReport.cpp
  bench/BenchRun.cpp
  bench/Contenders.cpp
  bench/PeerScene.cpp
  bench/Simulations.cpp
  bench/TetherSimulation.cpp
  ${plot_script_cpp}
)
target_include_directories(tether_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(tether_bench PRIVATE TETHER_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(tether_bench PUBLIC tether_sandbox PRIVATE tether_warnings)
if(box2d_FOUND)
  target_sources(tether_bench PRIVATE bench/Box2DSimulation.cpp)
  target_compile_definitions(tether_bench PRIVATE TETHER_HAVE_BOX2D)
  target_link_libraries(tether_bench PRIVATE box2d::box2d)
  message(STATUS "sandbox bench: Box2D ${box2d_VERSION} as a peer")
else()
  message(STATUS "sandbox bench: Box2D not found (Debian libbox2d-dev): the bench runs without it")
endif()
if(TETHER_BULLET_INCLUDE_DIR AND TETHER_BULLET_DYNAMICS AND TETHER_BULLET_COLLISION AND TETHER_BULLET_LINEAR_MATH)
  target_sources(tether_bench PRIVATE bench/BulletSimulation.cpp)
  target_compile_definitions(tether_bench PRIVATE TETHER_HAVE_BULLET BT_USE_DOUBLE_PRECISION)
  target_include_directories(tether_bench SYSTEM PRIVATE ${TETHER_BULLET_INCLUDE_DIR})
  target_link_libraries(tether_bench PRIVATE ${TETHER_BULLET_DYNAMICS} ${TETHER_BULLET_COLLISION} ${TETHER_BULLET_LINEAR_MATH})
  message(STATUS "sandbox bench: Bullet (double precision) as a peer")
else()
  message(STATUS "sandbox bench: Bullet not found (Debian libbullet-dev): the bench runs without it")
endif()

target_link_libraries(sandbox PRIVATE tether_bench)
