#include "sandbox/drawing/FrameView.h"

#include <algorithm>
#include <cfloat>

#include "sandbox/commands/Interruption.h"

namespace tether::sandbox {

namespace {

// The camera for a frame the size of the region, the scene file's settings applied.
render::Camera hintedCamera(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension, float aspect) {
  render::Camera camera = render::frameBounds(bounds, dimension, aspect);
  // A scene's camera frames what it shows as a 16:9 frame does; a narrower frame (the
  // window's scene beside its panels) shows that whole width too, and so more height.
  const float narrower = (16.0f / 9.0f) / aspect;
  const float widen = narrower > 1.001f ? narrower : 1.0f;  // 16:9 itself (720x405 too) as it is
  if (hint.center) camera.target = hint.center->cast<float>();
  if (hint.height) camera.orthoHeight = float(*hint.height) * widen;
  if (hint.distance) camera.distance = float(*hint.distance) * widen;
  if (hint.yawDegrees) camera.yawDegrees = float(*hint.yawDegrees);
  if (hint.pitchDegrees) camera.pitchDegrees = float(*hint.pitchDegrees);
  return camera;
}

// How far a run's framing follows its bodies: one and a half times the size of the scene
// at the start beyond it on every side. A swing (a chain released horizontally hangs its
// length below), a fall or a ride across the level stays in the picture; a run that blows
// up (a body thrown hundreds of metres) is not followed beyond it, so the rest of the
// scene stays large enough to see while the runaway leaves the frame.
Eigen::AlignedBox3f reachOf(const Eigen::AlignedBox3f& start) {
  if (start.isEmpty()) {
    return Eigen::AlignedBox3f(Eigen::Vector3f::Constant(-FLT_MAX), Eigen::Vector3f::Constant(FLT_MAX));
  }
  const float margin = std::max(1.5f * start.sizes().norm(), 1.0f);
  return Eigen::AlignedBox3f(start.min() - Eigen::Vector3f::Constant(margin), start.max() + Eigen::Vector3f::Constant(margin));
}

}  // namespace

FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension, int width, int height) {
  FrameView view;
  view.camera = hintedCamera(hint, bounds, dimension, float(width) / float(height));
  view.grid = render::gridFor(bounds, dimension);
  return view;
}

FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, int dimension,
                    const render::FrameLayout& layout) {
  const render::PixelRect& region = layout.scene;
  FrameView view;
  view.camera = render::placeInRegion(hintedCamera(hint, bounds, dimension, region.width() / region.height()),
                                      layout.width, layout.height, region);
  view.grid = render::gridFor(bounds, dimension);
  return view;
}

FrameView frameView(const CameraHint& hint, const Eigen::AlignedBox3f& bounds, const render::DrawList& list,
                    int width, int height) {
  return frameView(hint, bounds, list.dimension, render::layoutFrame(width, height, render::textNeedsOf(list)));
}

void RunFraming::extend(const RunFraming& other) {
  bounds.extend(other.bounds);
  largestError = std::max(largestError, other.largestError);
  largestImpulse = std::max(largestImpulse, other.largestImpulse);
  kinds |= other.kinds;
}

DrawOptions RunFraming::fixedFor(const DrawOptions& draw) const {
  DrawOptions fixed = draw;
  fixed.legendKinds = kinds;
  fixed.errorScale = largestError;
  fixed.impulseScale = largestImpulse;
  return fixed;
}

RunFraming frameRun(const std::string& sceneArgument, const SimulationOptions& simulation, long steps, long every,
                    const DrawOptions& draw) {
  Scene scene = loadSceneWithOptions(sceneArgument, simulation);
  return std::visit(
      [&](auto& world) {
        RunFraming framing;
        auto measure = [&] {
          framing.largestError = std::max(framing.largestError, largestColourValue(world, ColourBy::Error));
          framing.largestImpulse = std::max(framing.largestImpulse, largestColourValue(world, ColourBy::Impulse));
          framing.kinds |= kindsIn(world);
        };
        framing.bounds = buildDrawList(world, draw).bounds;
        const Eigen::AlignedBox3f reach = reachOf(framing.bounds);
        measure();
        for (long i = 1; i <= steps; ++i) {
          throwIfInterrupted();
          world.step();
          if (!world.isFinite()) break;  // the real run reports it
          measure();
          if (i % every == 0 || i == steps) {
            const Eigen::AlignedBox3f frame = buildDrawList(world, draw).bounds;
            if (frame.min().allFinite() && frame.max().allFinite()) framing.bounds.extend(frame.intersection(reach));
          }
        }
        return framing;
      },
      scene.world);
}

template <int D>
RunPicture pictureOfRun(const std::string& scene, const SimulationOptions& simulation, long steps, long every,
                        const World<D>& world, const SceneInfo& info, const DrawOptions& draw, int width, int height) {
  RunPicture picture;
  picture.framing = frameRun(scene, simulation, steps, every, draw);
  picture.draw = picture.framing.fixedFor(draw);
  picture.layout = render::layoutFrame(width, height, render::textNeedsOf(buildDrawList(world, picture.draw)));
  picture.view = frameView(info.camera, picture.framing.bounds, D, picture.layout);
  return picture;
}

template RunPicture pictureOfRun<2>(const std::string&, const SimulationOptions&, long, long, const World<2>&,
                                    const SceneInfo&, const DrawOptions&, int, int);
template RunPicture pictureOfRun<3>(const std::string&, const SimulationOptions&, long, long, const World<3>&,
                                    const SceneInfo&, const DrawOptions&, int, int);

long framingSteps(const SimulationOptions& simulation, const SceneInfo& info, double dt, long atLeast) {
  SimulationOptions sceneDuration = simulation;
  sceneDuration.steps.reset();
  sceneDuration.time.reset();
  return std::max(atLeast, stepsToRun(sceneDuration, info, dt));
}

}  // namespace tether::sandbox
