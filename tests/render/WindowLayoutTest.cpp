// The window's layout: the panels have their own places and the scene is framed in what
// they leave, so that no body of any built-in scene is ever drawn under a panel, at
// 1280x720 and at 1920x1080. Checked the way the window draws: the layout for the window's
// size, the scene framed on its whole run in the scene's rectangle, every primitive of
// every frame of the run projected through that camera.

#include <gtest/gtest.h>

#include "physics/scene/SceneLoader.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/commands/SimulationOptions.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/drawing/SceneDrawing.h"
#include "sandbox/panels/ViewLayout.h"
#include "sandbox/render/ImGuiLayer.h"

namespace tether::sandbox {
namespace {

// Whether a world point, projected through the camera into a frame of the rectangle's
// size, lands inside it (a pixel of slack for rounding).
bool inside(const render::Camera& camera, const PixelRect& rect, const Eigen::Vector3f& point) {
  Eigen::Vector2f pixel;
  if (!camera.project(point, int(rect.width()), int(rect.height()), pixel)) return false;
  return pixel.x() >= -1.0f && pixel.y() >= -1.0f && pixel.x() <= rect.width() + 1.0f && pixel.y() <= rect.height() + 1.0f;
}

// What a student watches of a world: every moving body (the corners of its shape's box,
// its radius round its centre) and every constraint's anchors. Static scenery (ground,
// cliffs, a level's rock) may run on past the edges of the view.
template <int D>
std::vector<Eigen::Vector3f> outline(const World<D>& world, const render::Camera& camera) {
  const Eigen::Matrix4f view = camera.view();
  const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose(), up = view.block<1, 3>(1, 0).transpose();
  auto world3 = [](const typename Space<D>::Vec& v) {
    Eigen::Vector3f p = Eigen::Vector3f::Zero();
    for (int k = 0; k < D; ++k) p[k] = float(v[k]);
    return p;
  };
  std::vector<Eigen::Vector3f> points;
  auto round = [&](const Eigen::Vector3f& c, float r) {
    for (const Eigen::Vector3f& d : {right, Eigen::Vector3f(-right), up, Eigen::Vector3f(-up)}) points.push_back(c + r * d);
  };
  for (const Body<D>& body : world.bodies()) {
    if (body.isStatic() || body.helper) continue;
    const Shape<D>& shape = body.shape;
    if (shape.type == ShapeType::Box) {
      for (int corner = 0; corner < (1 << D); ++corner) {
        typename Space<D>::Vec local = shape.halfExtents;
        for (int k = 0; k < D; ++k) local[k] *= (corner >> k) & 1 ? 1.0 : -1.0;
        points.push_back(world3(body.worldPoint(local)));
      }
    } else {
      round(world3(body.position), float(shape.radius + shape.halfLength));
    }
  }
  for (const auto& constraint : world.constraints()) {
    points.push_back(world3(world.bodies()[size_t(constraint->bodyA())].worldPoint(constraint->anchorA())));
    points.push_back(world3(world.bodies()[size_t(constraint->bodyB())].worldPoint(constraint->anchorB())));
  }
  return points;
}

TEST(WindowLayout, PanelsAndSceneNeverOverlap) {
  for (const auto& [width, height] : {std::pair{1280, 720}, std::pair{1920, 1080}, std::pair{800, 600}}) {
    for (bool dockOpen : {true, false}) {
      const ViewLayout layout = layoutView(width, height, render::ImGuiLayer::fontPixelsFor(height), dockOpen, false);
      EXPECT_FALSE(layout.scene.intersects(layout.sideBar));
      EXPECT_FALSE(layout.scene.intersects(layout.bottomDock));
      EXPECT_FALSE(layout.sideBar.intersects(layout.bottomDock));
      EXPECT_GT(layout.scene.width() * layout.scene.height(), 0.35f * float(width * height)) << "the scene gets too little";
      EXPECT_FLOAT_EQ(layout.scene.width() + layout.sideBar.width(), float(width));
    }
  }
}

TEST(WindowLayout, NoBodyOfABuiltInSceneIsDrawnUnderAPanel) {
  for (const auto& [width, height] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
    const ViewLayout layout = layoutView(width, height, render::ImGuiLayer::fontPixelsFor(height), true, false);
    for (const std::string& id : builtinSceneIds()) {
      Scene scene = loadSceneWithOptions(id, SimulationOptions{});
      std::visit(
          [&](auto& world) {
            DrawOptions draw;
            const long steps = framingSteps(SimulationOptions{}, scene.info, world.settings().dt, 0);
            const RunFraming framing = frameRun(id, SimulationOptions{}, steps, 1, draw);
            const FrameView view = frameView(scene.info.camera, framing.bounds, scene.info.dimension,
                                             int(layout.scene.width()), int(layout.scene.height()));
            // Within the bounds the run was framed on (a hundredth of their size of slack);
            // outside them only what a run that blew up threw away (FrameView.cpp: reachOf).
            const Eigen::Vector3f slack = Eigen::Vector3f::Constant(0.01f * framing.bounds.sizes().norm() + 1e-4f);
            const Eigen::AlignedBox3f framed(framing.bounds.min() - slack, framing.bounds.max() + slack);
            long outside = 0, checked = 0, runaway = 0;
            const long every = std::max(1L, steps / 120);
            for (long step = 0; step <= steps; ++step) {
              if (step % every == 0) {
                for (const Eigen::Vector3f& p : outline(world, view.camera)) {
                  if (!framed.contains(p)) {
                    ++runaway;
                    continue;
                  }
                  ++checked;
                  if (!inside(view.camera, layout.scene, p)) ++outside;
                }
              }
              if (step < steps) world.step();
            }
            EXPECT_EQ(outside, 0) << id << " at " << width << "x" << height << ": " << outside << " of " << checked
                                  << " points outside the scene's part of the window";
            if (runaway > 0) {
              EXPECT_GT(framing.largestError, 1.0) << id << ": " << runaway
                                                   << " points left the framing of a run that did not blow up";
            }
          },
          scene.world);
    }
  }
}

}  // namespace
}  // namespace tether::sandbox
