// The legend of frames and videos: one colour scale for every frame of a run (from the
// framing pass), so colours compare across frames; and a legend for colouring by kind
// that lists the kinds of constraint the scene has, in the colours they are drawn in.

#include <gtest/gtest.h>

#include "sandbox/drawing/FrameView.h"
#include "sandbox/drawing/OffscreenFrames.h"

namespace {

using namespace tether;
using namespace tether::sandbox;

struct RunFrames {
  RunPicture picture;
  std::vector<render::DrawList> lists;  // at the steps asked for
};

// The draw lists of a run as `run SCENE --frames DIR` draws them, at these steps.
RunFrames framesOf(const std::string& id, ColourBy colourBy, const std::vector<long>& at, bool ownScale = false) {
  Scene scene = loadSceneWithOptions(id, SimulationOptions{});
  return std::visit(
      [&](auto& world) {
        DrawOptions draw;
        draw.colourBy = colourBy;
        draw.overlay = true;
        draw.sceneName = scene.info.name;
        const long steps = stepsToRun(SimulationOptions{}, scene.info, world.settings().dt);
        RunFrames frames{pictureOfRun(id, SimulationOptions{}, steps, 1, world, scene.info, draw, 640, 360), {}};
        const DrawOptions options = ownScale ? draw : frames.picture.draw;
        for (long step = 0; step <= steps; ++step) {
          if (step > 0) world.step();
          if (std::find(at.begin(), at.end(), step) != at.end()) frames.lists.push_back(buildDrawList(world, options));
        }
        return frames;
      },
      scene.world);
}

TEST(Legend, TwoFramesOfOneRunHaveTheSameRange) {
  for (const ColourBy colourBy : {ColourBy::Error, ColourBy::Impulse}) {
    const RunFrames run = framesOf("hanging_chain", colourBy, {20, 300});
    ASSERT_EQ(run.lists.size(), 2u);
    const render::Legend &early = run.lists[0].legend, &late = run.lists[1].legend;
    EXPECT_TRUE(early.visible);
    EXPECT_EQ(early.minimum, late.minimum);
    EXPECT_EQ(early.maximum, late.maximum);
    // The top of the scale is the largest value over the whole run.
    const double largest = colourBy == ColourBy::Error ? run.picture.framing.largestError : run.picture.framing.largestImpulse;
    EXPECT_EQ(early.maximum, float(largest));
    // Each frame's own largest value would not do: it changes along the run.
    const RunFrames own = framesOf("hanging_chain", colourBy, {20, 300}, true);
    EXPECT_NE(own.lists[0].legend.maximum, own.lists[1].legend.maximum);
    EXPECT_LE(own.lists[0].legend.maximum, early.maximum);
    EXPECT_LE(own.lists[1].legend.maximum, early.maximum);
  }
}

// Drawn, the legend's strip of two frames is the same, pixel for pixel.
TEST(Legend, TheLegendStripOfTwoFramesIsTheSamePicture) {
  const RunFrames run = framesOf("hanging_chain", ColourBy::Error, {20, 300});
  FrameSettings settings;
  settings.width = 640;
  settings.height = 360;
  OffscreenFrames frames(settings);
  const render::Image early = frames.render(run.lists[0], run.picture.view);
  const render::Image late = frames.render(run.lists[1], run.picture.view);
  const render::PixelRect strip = run.picture.layout.legend;
  ASSERT_FALSE(strip.empty());
  const size_t begin = size_t(strip.top) * size_t(settings.width) * 4;
  const std::vector<std::uint8_t> earlyStrip(early.rgba.begin() + long(begin), early.rgba.end());
  const std::vector<std::uint8_t> lateStrip(late.rgba.begin() + long(begin), late.rgba.end());
  EXPECT_TRUE(earlyStrip == lateStrip);
  EXPECT_FALSE(early.rgba == late.rgba);  // the scene itself has moved
}

std::vector<std::string> entryNames(const render::Legend& legend) {
  std::vector<std::string> names;
  for (const render::LegendEntry& entry : legend.entries) names.push_back(entry.name);
  return names;
}

TEST(Legend, ColouredByKindTheLegendListsTheKindsTheSceneHas) {
  const struct {
    const char* scene;
    std::vector<std::string> kinds;
  } cases[] = {
      {"windmill", {"hinge", "weld"}},
      {"crate_bridge", {"hinge", "contact"}},
      {"lift", {"prismatic", "contact"}},
      {"springs", {"spring"}},
      {"newtons_cradle", {"rod", "contact"}},
      {"twisting_bridge", {"rod"}},  // its orientation constraints are not drawn
      {"ninja_rope", {"rope", "contact"}},
      {"heavy_rope", {"pin"}},
      {"snapping_bridge", {"hinge", "contact", "broken"}},  // broken by step 150: orange stubs
  };
  for (const auto& c : cases) {
    // At step 0 already, though contacts come only later (and the ninja rope is fired
    // later): the run's kinds, the same in every frame.
    const RunFrames run = framesOf(c.scene, ColourBy::Type, {0, 150});
    const render::Legend& legend = run.lists[0].legend;
    EXPECT_TRUE(legend.visible) << c.scene;
    EXPECT_EQ(entryNames(legend), c.kinds) << c.scene;
    EXPECT_EQ(entryNames(run.lists[1].legend), c.kinds) << c.scene;
    // Each kind's colour is the colour its constraints are drawn in.
    for (const render::LegendEntry& entry : legend.entries) {
      bool drawn = false;
      auto same = [&](const render::Colour& colour) {
        return colour.r == entry.colour.r && colour.g == entry.colour.g && colour.b == entry.colour.b;
      };
      for (const render::DrawList& list : run.lists) {
        for (const auto& sphere : list.spheres) drawn = drawn || same(sphere.colour);
        for (const auto& sphere : list.frontSpheres) drawn = drawn || same(sphere.colour);
        for (const auto& tube : list.tubes) drawn = drawn || same(tube.colour);
      }
      EXPECT_TRUE(drawn) << c.scene << ": nothing is drawn in the colour of " << entry.name;
    }
  }
}

}  // namespace
