// The framing pass over a run: a scene that blows up is not followed out of sight, so the
// rest of it stays large in the picture; a run that stays put is framed on all of it.

#include <gtest/gtest.h>

#include "sandbox/commands/SimulationOptions.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/drawing/SceneDrawing.h"

namespace tether::sandbox {
namespace {

Eigen::AlignedBox3f startBounds(const std::string& scene, const SimulationOptions& simulation) {
  Scene loaded = loadSceneWithOptions(scene, simulation);
  return std::visit([](const auto& world) { return buildDrawList(world, DrawOptions{}).bounds; }, loaded.world);
}

// loaded_chain under Gauss-Seidel with Baumgarte and warm starting throws its load
// hundreds of metres within 10 s (README: 558 m); the framing stays within one and a half
// times the chain's start size beyond it on each side, so the chain stays in sight.
TEST(RunFraming, ABlowUpIsNotFollowedOutOfSight) {
  SimulationOptions simulation;
  simulation.solver = "gauss-seidel";
  const Eigen::AlignedBox3f start = startBounds("loaded_chain", simulation);
  const RunFraming framing = frameRun("loaded_chain", simulation, 600, 1, DrawOptions{});
  const float startSide = start.sizes().maxCoeff(), framedSide = framing.bounds.sizes().maxCoeff();
  EXPECT_GT(framing.largestError, 10.0) << "the run was expected to blow up (it is the point of the test)";
  EXPECT_LE(framedSide, startSide + 3.0f * start.sizes().norm() + 1e-3f);
  // Followed to hundreds of metres the chain would be a hundredth of the frame.
  EXPECT_GE(startSide / framedSide, 0.1f);
}

// A chain released horizontally swings down its whole length: all of it stays framed.
TEST(RunFraming, ASwingIsFramedWhole) {
  const SimulationOptions simulation;
  const RunFraming framing = frameRun("hanging_chain", simulation, 600, 1, DrawOptions{});
  Scene scene = loadSceneWithOptions("hanging_chain", simulation);
  std::visit(
      [&](auto& world) {
        for (int i = 0; i < 600; ++i) {
          world.step();
          const Eigen::AlignedBox3f now = buildDrawList(world, DrawOptions{}).bounds;
          ASSERT_TRUE(framing.bounds.contains(now)) << "step " << i + 1 << " leaves the framing";
        }
      },
      scene.world);
}

}  // namespace
}  // namespace tether::sandbox
