#include "sandbox/drawing/FrameView.h"

#include <algorithm>

#include "sandbox/commands/Interruption.h"

namespace tether::sandbox {

FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension, int width, int height) {
  FrameView view;
  view.camera = render::frameBounds(bounds, dimension, float(width) / float(height));
  view.grid = render::gridFor(bounds, dimension);
  // A scene's camera frames what it shows as a 16:9 frame does; a narrower frame (the
  // window's scene beside its panels) shows that whole width too, and so more height.
  const float aspect = float(width) / float(height);
  const float narrower = (16.0f / 9.0f) / aspect;
  const float widen = narrower > 1.001f ? narrower : 1.0f;  // 16:9 itself (720x405 too) as it is
  if (hint.center) view.camera.target = hint.center->cast<float>();
  if (hint.height) view.camera.orthoHeight = float(*hint.height) * widen;
  if (hint.distance) view.camera.distance = float(*hint.distance) * widen;
  if (hint.yawDegrees) view.camera.yawDegrees = float(*hint.yawDegrees);
  if (hint.pitchDegrees) view.camera.pitchDegrees = float(*hint.pitchDegrees);
  return view;
}

Eigen::AlignedBox3f boundsOverRun(const std::string& sceneArgument, const SimulationOptions& simulation, long steps,
                                  long every, const DrawOptions& draw) {
  Scene scene = loadSceneWithOptions(sceneArgument, simulation);
  return std::visit(
      [&](auto& world) {
        Eigen::AlignedBox3f bounds = buildDrawList(world, draw).bounds;
        for (long i = 1; i <= steps; ++i) {
          throwIfInterrupted();
          world.step();
          if (!world.isFinite()) break;  // the real run reports it
          if (i % every == 0 || i == steps) {
            const Eigen::AlignedBox3f frame = buildDrawList(world, draw).bounds;
            if (frame.min().allFinite() && frame.max().allFinite()) bounds.extend(frame);
          }
        }
        return bounds;
      },
      scene.world);
}

long framingSteps(const SimulationOptions& simulation, const SceneInfo& info, double dt, long atLeast) {
  SimulationOptions sceneDuration = simulation;
  sceneDuration.steps.reset();
  sceneDuration.time.reset();
  return std::max(atLeast, stepsToRun(sceneDuration, info, dt));
}

}  // namespace tether::sandbox
