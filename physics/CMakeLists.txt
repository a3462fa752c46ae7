# The physics library: bodies, constraints, solvers, the world's step. No GL, no UI,
# no file I/O.
add_library(tether_physics
  body/Shape.cpp
  constraints/BallSocketConstraint.cpp
  constraints/HingeConstraint.cpp
  solvers/ConstraintMatrix.cpp
  solvers/DirectSolver.cpp
  solvers/ExactRowSolve.cpp
  solvers/GaussSeidelSolver.cpp
  solvers/RowColouring.cpp
  solvers/SweepOrder.cpp
  solvers/JacobiSolver.cpp
  solvers/SoftStepSolver.cpp
  solvers/TreeElimination.cpp
  solvers/TutorialSolver.cpp
  solvers/XpbdSolver.cpp
  solvers/AvbdSolver.cpp
  solvers/SolverFactory.cpp
  collision/Collide.cpp
  collision/ContactFinder.cpp
  collision/ContactManager.cpp
  collision/RayCast.cpp
  collision/SegmentChain.cpp
  demos/Grab.cpp
  demos/NinjaRope.cpp
  terrain/MarchingSquares.cpp
  terrain/OutlineSimplify.cpp
  terrain/Terrain.cpp
  world/World.cpp
  world/WorldHistory.cpp
  world/Measures.cpp
)
target_include_directories(tether_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tether_physics PUBLIC Eigen3::Eigen PRIVATE tether_warnings)

# Scene files: JSON text <-> World. Parses text it is given; reading the file is the
# caller's business.
add_library(tether_scene
  scene/SceneLoader.cpp
  scene/ChainGenerator.cpp
  scene/JsonFields.cpp
  scene/JsonPrescan.cpp
)
target_link_libraries(tether_scene PUBLIC tether_physics nlohmann_json::nlohmann_json
  PRIVATE tether_warnings)
