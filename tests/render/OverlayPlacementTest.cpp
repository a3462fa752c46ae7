// The overlay and the legend have their own strips of the frame, and the camera frames
// the scene clear of them: for every built-in scene and every step of its run, at
// 640x360 and 1280x720 with the overlay, no body's drawn extent (its shape projected
// through the frame's camera) meets the overlay's rectangle or the legend's, both laid
// out as the text layer draws them. A rendered check backs the geometry: drawn without
// its text, what lands in the strips' rectangles is the grid and the background only.

#include <gtest/gtest.h>

#include <array>

#include "physics/collision/SegmentChain.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/drawing/OffscreenFrames.h"
#include "sandbox/render/OffscreenRenderer.h"

namespace {

using namespace tether;
using namespace tether::sandbox;

struct FrameSize {
  int width, height;
};
constexpr std::array<FrameSize, 2> sizes = {{{640, 360}, {1280, 720}}};

Eigen::Vector3f toVec3(const Eigen::Vector2d& v) { return Eigen::Vector3f(float(v.x()), float(v.y()), 0.0f); }
Eigen::Vector3f toVec3(const Eigen::Vector3d& v) { return v.cast<float>(); }
Eigen::Matrix3f toMatrix(double angle) {
  Eigen::Matrix3f r = Eigen::Matrix3f::Identity();
  r.topLeftCorner<2, 2>() = Eigen::Rotation2Df(float(angle)).toRotationMatrix();
  return r;
}
Eigen::Matrix3f toMatrix(const Eigen::Quaterniond& q) { return q.toRotationMatrix().cast<float>(); }

// The corners of a box about centre with these half extents along these axes.
void addBoxCorners(std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& centre, const Eigen::Matrix3f& axes,
                   const Eigen::Vector3f& half) {
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f sign((i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f, (i & 4) ? 1.0f : -1.0f);
    points.push_back(centre + axes * half.cwiseProduct(sign));
  }
}

// Points whose projections bound what the body's shape covers in the frame (a ball's or a
// capsule's by the cube about it; a 2D box as the slab it is drawn as). Planes are the
// unbounded ground and have none.
template <int D>
std::vector<Eigen::Vector3f> shapePoints(const Body<D>& body) {
  std::vector<Eigen::Vector3f> points;
  const Eigen::Vector3f centre = toVec3(body.position);
  const Eigen::Matrix3f rotation = toMatrix(body.rotation);
  switch (body.shape.type) {
    case ShapeType::Box: {
      Eigen::Vector3f half = Eigen::Vector3f::Zero();
      half.head<D>() = body.shape.halfExtents.template cast<float>();
      if constexpr (D == 2) half.z() = 0.3f * std::min(half.x(), half.y());
      addBoxCorners(points, centre, rotation, half);
      break;
    }
    case ShapeType::Sphere:
      addBoxCorners(points, centre, Eigen::Matrix3f::Identity(), Eigen::Vector3f::Constant(float(body.shape.radius)));
      break;
    case ShapeType::Capsule: {
      const Eigen::Vector3f axis = rotation * Eigen::Vector3f(float(body.shape.halfLength), 0, 0);
      for (const Eigen::Vector3f& end : {Eigen::Vector3f(centre - axis), Eigen::Vector3f(centre + axis)}) {
        addBoxCorners(points, end, Eigen::Matrix3f::Identity(), Eigen::Vector3f::Constant(float(body.shape.radius)));
      }
      break;
    }
    case ShapeType::Point:
      points.push_back(centre);
      break;
    case ShapeType::Chain:
      if constexpr (D == 2) {
        const SegmentChain& chain = *body.shape.chain;
        for (const auto& corner : {chain.low, chain.high, Eigen::Vector2d(chain.low.x(), chain.high.y()),
                                   Eigen::Vector2d(chain.high.x(), chain.low.y())}) {
          points.push_back(toVec3(body.worldPoint(corner)));
        }
      }
      break;
    case ShapeType::Plane:
      break;
  }
  return points;
}

// The pixel rectangle the points project to; empty when there are none.
render::PixelRect projectedExtent(const std::vector<Eigen::Vector3f>& points, const render::Camera& camera, int width,
                                  int height) {
  render::PixelRect extent{1e30f, 1e30f, -1e30f, -1e30f};
  for (const Eigen::Vector3f& point : points) {
    Eigen::Vector2f pixel;
    if (!camera.project(point, width, height, pixel)) continue;
    extent.left = std::min(extent.left, pixel.x());
    extent.top = std::min(extent.top, pixel.y());
    extent.right = std::max(extent.right, pixel.x());
    extent.bottom = std::max(extent.bottom, pixel.y());
  }
  return extent;
}

template <int D>
int dimensionOf(const World<D>&) {
  return D;
}

struct SceneCheck {
  long steps = 0;
  long bodyFrames = 0;  // bodies checked, summed over the steps
};

// Whether every point is inside the bounds the run was framed on (to a hundredth of
// their size). Outside them is only a body a run that blew up threw away: the framing
// does not follow it out of sight (FrameView.cpp: reachOf).
bool insideFraming(const std::vector<Eigen::Vector3f>& points, const Eigen::AlignedBox3f& framed) {
  const Eigen::Vector3f slack = Eigen::Vector3f::Constant(0.01f * framed.sizes().norm() + 1e-4f);
  const Eigen::AlignedBox3f grown(framed.min() - slack, framed.max() + slack);
  for (const Eigen::Vector3f& p : points) {
    if (!grown.contains(p)) return false;
  }
  return true;
}

// Runs whose bodies leave the framing must be runs that blew up.
constexpr double blownUpError = 1.0;  // metres of joint error

template <int D>
SceneCheck checkRun(const std::string& id, World<D>& world, const SceneInfo& info, FrameSize size) {
  DrawOptions draw;
  draw.overlay = true;
  draw.sceneName = info.name;
  const SimulationOptions simulation;
  const long steps = stepsToRun(simulation, info, world.settings().dt);
  // As `sandbox run SCENE --frames DIR --overlay --size WxH` frames it.
  const RunPicture picture = pictureOfRun(id, simulation, steps, 1, world, info, draw, size.width, size.height);
  const render::FrameLayout& layout = picture.layout;
  const std::string where = id + " at " + std::to_string(size.width) + "x" + std::to_string(size.height);
  EXPECT_FALSE(layout.overlay.empty()) << where;
  // The |C| legend is the constraints' scale: a scene of contacts only (stack_ratio) has none.
  if (!world.constraints().empty()) {
    EXPECT_FALSE(layout.legend.empty()) << where;
  }
  EXPECT_FALSE(layout.scene.intersects(layout.overlay)) << where;
  EXPECT_FALSE(layout.scene.intersects(layout.legend)) << where;
  SceneCheck check;
  long runaways = 0;
  for (long step = 0; step <= steps; ++step) {
    if (step > 0) world.step();
    for (const Body<D>& body : world.bodies()) {
      if (body.helper) continue;
      const std::vector<Eigen::Vector3f> points = shapePoints(body);
      if (points.empty()) continue;
      if (!insideFraming(points, picture.framing.bounds)) {
        ++runaways;
        continue;
      }
      const render::PixelRect extent = projectedExtent(points, picture.view.camera, size.width, size.height);
      ++check.bodyFrames;
      const bool clear = !extent.intersects(layout.overlay) && !extent.intersects(layout.legend);
      EXPECT_TRUE(clear) << where << ", step " << step << ": " << body.name << " is drawn over x " << extent.left
                         << " to " << extent.right << ", y " << extent.top << " to " << extent.bottom
                         << "; the overlay ends at y " << layout.overlay.bottom << ", the legend starts at y "
                         << layout.legend.top;
      if (!clear) return check;  // one message per scene and size
    }
  }
  if (runaways > 0) {
    EXPECT_GT(picture.framing.largestError, blownUpError)
        << where << ": " << runaways << " bodies left the framing of a run that did not blow up";
  }
  check.steps = steps;
  return check;
}

TEST(OverlayPlacement, NoBodyOfAnyBuiltInSceneIsDrawnUnderTheOverlayOrTheLegend) {
  int scenes = 0;
  for (const std::string& id : builtinSceneIds()) {
    for (const FrameSize size : sizes) {
      Scene scene = loadSceneWithOptions(id, SimulationOptions{});
      const SceneCheck check =
          std::visit([&](auto& world) { return checkRun(id, world, scene.info, size); }, scene.world);
      EXPECT_GT(check.bodyFrames, 0) << id;
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 25);
}

// The strips hold the text only: drawn without its text, a frame's strip rectangles are
// the same pixels as a frame of the grid alone in the same view, at the first, middle
// and last steps of each run (scenes on an unbounded ground plane excepted: the ground
// goes on under the strips).
TEST(OverlayPlacement, RenderedWithoutTextTheStripsShowNoBody) {
  const FrameSize size = sizes[0];
  FrameSettings settings;
  settings.width = size.width;
  settings.height = size.height;
  OffscreenFrames frames(settings);
  render::DrawList empty;
  int compared = 0;
  for (const std::string& id : builtinSceneIds()) {
    Scene scene = loadSceneWithOptions(id, SimulationOptions{});
    std::visit(
        [&](auto& world) {
          for (const auto& body : world.bodies()) {
            if (body.shape.type == ShapeType::Plane) return;
          }
          DrawOptions draw;
          draw.overlay = true;
          draw.sceneName = scene.info.name;
          const long steps = stepsToRun(SimulationOptions{}, scene.info, world.settings().dt);
          const RunPicture picture =
              pictureOfRun(id, SimulationOptions{}, steps, 1, world, scene.info, draw, size.width, size.height);
          empty.dimension = dimensionOf(world);
          const render::Image background = frames.render(empty, picture.view);
          for (long step = 0; step <= steps; ++step) {
            if (step > 0) world.step();
            if (step != 0 && step != steps / 2 && step != steps) continue;
            // A body thrown out of the framing by a blow-up leaves the frame through the strips.
            bool runaway = false;
            for (const auto& body : world.bodies()) {
              if (!body.helper && !insideFraming(shapePoints(body), picture.framing.bounds)) runaway = true;
            }
            if (runaway) {
              EXPECT_GT(picture.framing.largestError, blownUpError) << id << ", step " << step;
              continue;
            }
            render::DrawList list = buildDrawList(world, picture.draw);
            list.overlayLines.clear();
            list.legend.visible = false;
            list.labels.clear();
            const render::Image image = frames.render(list, picture.view);
            for (const render::PixelRect& strip : {picture.layout.overlay, picture.layout.legend}) {
              long differing = 0;
              for (int y = int(strip.top); y < int(strip.bottom); ++y) {
                for (int x = int(strip.left); x < int(strip.right); ++x) {
                  const size_t at = (size_t(y) * size_t(size.width) + size_t(x)) * 4;
                  for (int c = 0; c < 3; ++c) differing += image.rgba[at + size_t(c)] != background.rgba[at + size_t(c)];
                }
              }
              EXPECT_EQ(differing, 0) << id << ", step " << step << ": something is drawn in the strip from y "
                                      << strip.top << " to " << strip.bottom;
            }
            ++compared;
          }
        },
        scene.world);
  }
  EXPECT_GE(compared, 60);
}

}  // namespace
