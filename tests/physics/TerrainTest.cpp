// The ninja rope on a terrain traced from a bitmap, against what the picture says: the
// rope hooks where the aim's ray first meets the ground, computed by hand from the
// cells; it wraps round a corner of the ground and unwraps; a worm dropped into a valley
// comes to rest on its walls; a crater takes exactly the cells within its radius, and a
// rope hooked there lets go.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/collision/SegmentChain.h"
#include "physics/demos/NinjaRope.h"
#include "physics/terrain/Terrain.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TerrainPictures.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using Vec = Eigen::Vector2d;

WorldSettings<2> ropeSettings() {
  WorldSettings<2> settings = testing::settingsWith<2>(Vec(0, -9.81), 1.0 / 60.0, 8, 0.2, true, 8);
  settings.solver.type = "position-projection";
  settings.contacts = true;
  return settings;
}

NinjaRope& addRope(World<2>& world, const std::string& worm, double maxLength) {
  NinjaRopeSettings rope;
  rope.worm = worm;
  rope.maxLength = maxLength;
  rope.minLength = 0.5;
  return dynamic_cast<NinjaRope&>(world.addController(std::make_unique<NinjaRope>(world, std::move(rope))));
}

Terrain& addTerrain(World<2>& world, TerrainBitmap bitmap, double simplify) {
  TerrainSettings settings;
  settings.simplifyTolerance = simplify;
  return dynamic_cast<Terrain&>(world.addController(std::make_unique<Terrain>(world, std::move(bitmap), settings)));
}

// 20 x 12 cells of half a metre from (-5, 0): ground below, a ceiling of cells 4..15 in
// rows 9..11, and a block of cells 9..10 in rows 5..6 in between.
TerrainBitmap ceilingAndBlock() {
  return testing::bitmapFromPicture(
      {
          "....############....",  // row 11: y 5.5 .. 6
          "....############....",
          "....############....",  // row 9: y 4.5 .. 5, its underside at y = 4.5
          "....................",
          "....................",
          ".........##.........",  // row 6
          ".........##.........",  // row 5: the block's underside at y = 2.5, x -0.5 .. 0.5
          "....................",
          "....................",
          "....................",
          "####################",
          "####################",  // row 0
      },
      0.5, Vec(-5, 0));
}

// Where the hook must be: the point on the outline the ray meets, moved the rope's 1 mm
// out along the outline's normal there.
void expectHookAt(const NinjaRope& rope, const Vec& onGround, const Vec& normal, double tolerance) {
  ASSERT_TRUE(rope.attached());
  const Vec expected = onGround + NinjaRope::cornerOffset * normal;
  EXPECT_NEAR((rope.pivots()[0] - expected).norm(), 0.0, tolerance)
      << "hooked at (" << rope.pivots()[0].x() << ", " << rope.pivots()[0].y() << "), expected (" << expected.x() << ", "
      << expected.y() << ")";
}

// By hand: marching squares puts a flat underside on the cells' boundary and cuts a
// corner with a 45-degree chamfer from half a cell along one side to half a cell along
// the other. (simplify 0: the traced outline itself.)
TEST(TerrainRope, HooksWhereTheRayFirstMeetsTheGround) {
  struct Shot {
    Vec from, aim, onGround, normal;
    const char* what;
  };
  const double s = 1.0 / std::sqrt(2.0);
  const Shot shots[] = {
      // Up and to the right from (-3, 1.5) at 45 degrees: the ceiling's underside y = 4.5 at x = 0.
      {Vec(-3, 1.5), Vec(1, 1), Vec(0, 4.5), Vec(0, -1), "the ceiling's underside"},
      // Straight up from (0.2, 1.5): the block (rows 5..6) is in the way before the ceiling.
      {Vec(0.2, 1.5), Vec(0, 1), Vec(0.2, 2.5), Vec(0, -1), "the block, first in the way"},
      // Straight up at x = -2.9: the ceiling's bottom-left corner, cells from x = -3 (cell 4),
      // is cut from (-3, 4.75) to (-2.75, 4.5); at x = -2.9 that chamfer is at y = 4.65.
      {Vec(-2.9, 1.5), Vec(0, 1), Vec(-2.9, 4.65), Vec(-s, -s), "the ceiling's chamfered corner"},
  };
  for (const Shot& shot : shots) {
    World<2> world(ropeSettings());
    addTerrain(world, ceilingAndBlock(), 0.0);
    testing::addBody<2>(world, "worm", Shape<2>::sphere(0.1), shot.from, 1.0);
    NinjaRope& rope = addRope(world, "worm", 10.0);
    ASSERT_TRUE(rope.fire(world, shot.aim)) << shot.what;
    SCOPED_TRACE(shot.what);
    expectHookAt(rope, shot.onGround, shot.normal, 1e-9);
    EXPECT_NEAR(rope.length(), (rope.pivots()[0] - shot.from).norm(), 1e-12);
  }
  // Simplified (by a cell, the default), the outline moves by at most that much.
  World<2> world(ropeSettings());
  addTerrain(world, ceilingAndBlock(), -1.0);
  testing::addBody<2>(world, "worm", Shape<2>::sphere(0.1), Vec(-3, 1.5), 1.0);
  NinjaRope& rope = addRope(world, "worm", 10.0);
  ASSERT_TRUE(rope.fire(world, Vec(1, 1)));
  expectHookAt(rope, Vec(0, 4.5), Vec(0, -1), 0.5 * std::sqrt(2.0));
  std::printf("hook on the simplified outline: %.2e m from the traced one's\n",
              (rope.pivots()[0] - Vec(0, 4.5 - NinjaRope::cornerOffset)).norm());
  // Nothing within reach: no hook.
  NinjaRope& shortRope = addRope(world, "worm", 2.0);
  EXPECT_FALSE(shortRope.fire(world, Vec(1, 1)));
  EXPECT_FALSE(shortRope.attached());
}

// The girder test of NinjaRopeTest on terrain: a hook under a ceiling at (0, 5), a worm
// on a taut 5 m rope let go from (-3, 1), and a block of cells whose bottom-left corner
// is in its swing. The block covers x 1.2 .. 1.7, y 3 .. 3.5 (cells of 10 cm); marching
// squares cuts its corner from (1.2, 3.05) to (1.25, 3): the rope, turning about the hook,
// meets (1.2, 3.05) first (31.6 degrees from the vertical, against 32.0).
TEST(TerrainRope, WrapsRoundACornerOfTheGroundAndUnwraps) {
  World<2> world(ropeSettings());
  const TerrainBitmap bitmap = testing::bitmapWhere(100, 60, 0.1, Vec(-5, 0), [](int i, int j) {
    return (j >= 50 && i >= 10 && i < 90) || (i >= 62 && i < 67 && j >= 30 && j < 35);
  });
  addTerrain(world, bitmap, 0.0);
  testing::addBody<2>(world, "worm", Shape<2>::sphere(0.1), Vec(-3, 1), 1.0);
  NinjaRope& rope = addRope(world, "worm", 10.0);
  ASSERT_TRUE(rope.fire(world, Vec(3, 4)));  // up to the ceiling's underside at (0, 5)
  expectHookAt(rope, Vec(0, 5), Vec(0, -1), 1e-9);
  const double length = rope.length();
  const Vec corner(1.2, 3.05);
  bool wrapped = false;
  size_t mostPivots = 1;
  for (int step = 0; step < 240 && !(wrapped && rope.pivots().size() == 1); ++step) {
    world.step();
    mostPivots = std::max(mostPivots, rope.pivots().size());
    if (rope.pivots().size() >= 2 && !wrapped) {
      wrapped = true;
      // The pivot sits on the corner, 1 mm out along its bisector (-0.92, -0.38).
      EXPECT_NEAR((rope.pivots()[1] - corner).norm(), NinjaRope::cornerOffset, 1e-9);
      EXPECT_NEAR(rope.length(), length, 5e-3);
    }
  }
  ASSERT_TRUE(wrapped);
  EXPECT_EQ(rope.pivots().size(), 1u) << "the rope unwraps on the swing back";
  EXPECT_EQ(rope.unwrapsMade(), rope.wrapsMade());
  EXPECT_NEAR(rope.length(), length, 5e-3);
  std::printf("terrain rope: %d wraps and %d unwraps, at most %zu pivots, length kept to %.2e m\n", rope.wrapsMade(),
              rope.unwrapsMade(), mostPivots, std::abs(rope.length() - length));
}

// The same swing, and the block blown away while the rope is wrapped round its corner:
// the corner is no longer a pivot, the hook holds, and the rope keeps its length.
TEST(TerrainRope, ACornerBlownAwayIsNoLongerAPivot) {
  World<2> world(ropeSettings());
  Terrain& terrain = addTerrain(world, testing::bitmapWhere(100, 60, 0.1, Vec(-5, 0), [](int i, int j) {
    return (j >= 50 && i >= 10 && i < 90) || (i >= 62 && i < 67 && j >= 30 && j < 35);
  }), 0.0);
  testing::addBody<2>(world, "worm", Shape<2>::sphere(0.1), Vec(-3, 1), 1.0);
  NinjaRope& rope = addRope(world, "worm", 10.0);
  ASSERT_TRUE(rope.fire(world, Vec(3, 4)));
  const double length = rope.length();
  for (int step = 0; step < 240 && rope.pivots().size() < 2; ++step) world.step();
  ASSERT_GE(rope.pivots().size(), 2u);
  EXPECT_GT(rope.explode(world, Vec(1.45, 3.25), 0.5), 0);  // the whole block
  EXPECT_EQ(terrain.bitmap().solidCount(), 80 * 10);       // only the ceiling is left
  EXPECT_TRUE(rope.attached());
  EXPECT_EQ(rope.pivots().size(), 1u);
  EXPECT_EQ(rope.releasesByExplosion(), 0);
  EXPECT_NEAR(rope.length(), length, 5e-3);
  std::printf("corner blown away: %zu pivot left, length kept to %.2e m\n", rope.pivots().size(),
              std::abs(rope.length() - length));
  for (int step = 0; step < 30; ++step) world.step();
  EXPECT_TRUE(rope.attached());
  EXPECT_EQ(rope.pivots().size(), 1u);  // nothing left to wrap round
}

// A V-shaped valley of 45-degree staircases (cells of 10 cm): by marching squares the
// right wall is the line y = x - 2.05 m, the left wall y = 1.95 m - x (the traced outline,
// not simplified). A circle of 35 cm dropped in off-centre comes to rest touching both
// walls, its centre r sqrt(2) above their meeting point (2, -0.05): at y = 0.445 m.
TEST(TerrainContact, AWormDroppedIntoAValleyComesToRestOnItsWalls) {
  WorldSettings<2> settings = ropeSettings();
  World<2> world(settings);
  const int middle = 20;
  addTerrain(world, testing::bitmapWhere(40, 30, 0.1, Vec::Zero(), [&](int i, int j) {
               return j < i - middle || j < middle - 1 - i;
             }), 0.0);
  const double r = 0.35;
  Body<2> worm;
  worm.name = "worm";
  worm.shape = Shape<2>::sphere(r);
  worm.position = Vec(2.6, 1.8);
  worm.friction = 0.8;
  worm.angularDamping = 1.0;
  worm.setMass(1.0);
  const int index = world.addBody(std::move(worm));
  // Depth into a wall: r less the distance from the centre to the wall's line.
  auto penetration = [&](const Vec& c) {
    const double right = (c.x() - c.y() - 2.05) / std::sqrt(2.0);   // x - y = 2.05 on the right wall
    const double left = (2.0 - c.x() - c.y() - 0.05) / -std::sqrt(2.0) ;
    return r - std::min(std::abs(right), std::abs(left));
  };
  double worst = -1.0;
  for (int step = 0; step < 600; ++step) {
    world.step();
    worst = std::max(worst, penetration(world.bodies()[size_t(index)].position));
  }
  const Body<2>& rest = world.bodies()[size_t(index)];
  EXPECT_LT(worst, 0.01) << "deepest penetration over the run";
  EXPECT_LT(rest.linearVelocity.norm(), 1e-3);
  EXPECT_NEAR(rest.position.x(), 2.0, 0.01);
  EXPECT_NEAR(rest.position.y(), -0.05 + r * std::sqrt(2.0), 0.01);
  std::printf("worm in a valley: rests at (%.4f, %.4f), expected (2, %.4f); deepest penetration %.2e m, speed %.1e m/s\n",
              rest.position.x(), rest.position.y(), -0.05 + r * std::sqrt(2.0), worst, rest.linearVelocity.norm());
}

// The flat-ground case, and with the level's own numbers: a 35 cm worm dropped from 1 m
// onto ground whose top is the boundary of row 9 (y = 0.8 m at 8 cm a cell).
TEST(TerrainContact, AWormDroppedOnFlatGroundRestsOnIt) {
  World<2> world(ropeSettings());
  addTerrain(world, testing::bitmapWhere(60, 30, 0.08, Vec(-2.4, 0), [](int, int j) { return j < 10; }), -1.0);
  const int worm = testing::addBody<2>(world, "worm", Shape<2>::sphere(0.35), Vec(0, 2.15), 1.0);
  double worst = -1.0;
  for (int step = 0; step < 300; ++step) {
    world.step();
    worst = std::max(worst, 0.8 + 0.35 - world.bodies()[size_t(worm)].position.y());
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(world.bodies()[size_t(worm)].position.y(), 1.15, 0.01);
  EXPECT_LT(world.bodies()[size_t(worm)].linearVelocity.norm(), 1e-3);
  std::printf("worm on flat ground: deepest penetration %.2e m, at rest %.2e m above\n", worst,
              world.bodies()[size_t(worm)].position.y() - 1.15);
}

// Gauss's circle problem by hand: cell centres within r of a cell's centre number 1, 5,
// 9, 13, 21 for r = 0, 1, 1.5 (past sqrt 2), 2, 2.25 (past sqrt 5) cells.
TEST(TerrainCrater, RemovesExactlyTheCellsWithinItsRadius) {
  for (const auto& [radiusInCells, expected] : {std::pair{0.0, 1}, {1.0, 5}, {1.5, 9}, {2.0, 13}, {2.25, 21}}) {
    World<2> world(ropeSettings());
    Terrain& terrain = addTerrain(world, testing::bitmapWhere(20, 20, 0.25, Vec::Zero(), [](int, int) { return true; }), -1.0);
    EXPECT_EQ(terrain.carve(world, terrain.bitmap().cellCentre(10, 10), radiusInCells * 0.25), expected) << radiusInCells;
  }
  // Off the grid, against the definition cell by cell: a crater of 0.77 m at (1.23, 2.0)
  // in ground of 5 cm cells takes the solid cells whose centres are within 0.77 m, and
  // no other cell changes.
  World<2> world(ropeSettings());
  Terrain& terrain = addTerrain(world, testing::bitmapWhere(80, 60, 0.05, Vec(0, 0), [](int i, int j) {
                                  return j < 45 && (i + j) % 7 != 0;  // ground with some air pockets
                                }), -1.0);
  const TerrainBitmap before = terrain.bitmap();
  const Vec centre(1.23, 2.0);
  const double radius = 0.77;
  const int removed = terrain.carve(world, centre, radius);
  int expected = 0, wrong = 0;
  for (int j = 0; j < before.height; ++j) {
    for (int i = 0; i < before.width; ++i) {
      const bool inCrater = (before.cellCentre(i, j) - centre).norm() <= radius;
      expected += before.isSolid(i, j) && inCrater;
      wrong += terrain.bitmap().isSolid(i, j) != (before.isSolid(i, j) && !inCrater);
    }
  }
  EXPECT_EQ(removed, expected);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(terrain.cratersMade(), 1);
  // The outline was traced again: the ground's shape now has the crater in it.
  const Body<2>& ground = world.bodies()[size_t(terrain.body())];
  EXPECT_EQ(ground.shape.chain.get(), &terrain.outline());
  std::printf("crater: %d cells of 5 cm within 0.77 m (pi r^2 / s^2 = %.0f, less the air above and in the ground)\n", removed,
              3.14159265358979 * radius * radius / (0.05 * 0.05));
}

// A rope hooked under the ceiling, and a crater of 1.2 m blown there: no ground is left
// within reach of the hook (2 cells, 1 m), so the rope lets go and the worm falls freely.
// A crater elsewhere leaves it hooked.
TEST(TerrainCrater, ARopeHookedInACraterLetsGo) {
  World<2> world(ropeSettings());
  TerrainBitmap bitmap = ceilingAndBlock();
  for (int i = 9; i <= 10; ++i) {
    for (int j = 5; j <= 6; ++j) bitmap.setSolid(i, j, false);  // no block: only the ceiling
  }
  Terrain& terrain = addTerrain(world, bitmap, -1.0);
  const int worm = testing::addBody<2>(world, "worm", Shape<2>::sphere(0.1), Vec(-2, 2.5), 1.0);
  NinjaRope& rope = addRope(world, "worm", 10.0);
  ASSERT_TRUE(rope.fire(world, Vec(1, 1)));  // to (0, 4.5)
  const Vec hook = rope.pivots()[0];
  for (int step = 0; step < 3; ++step) world.step();

  EXPECT_GT(rope.explode(world, Vec(-4.5, 0.5), 0.6), 0);  // the ground, far from the hook
  EXPECT_TRUE(rope.attached());
  EXPECT_EQ(terrain.cratersMade(), 1);

  EXPECT_GT(rope.explode(world, hook, 1.2), 0);
  EXPECT_FALSE(rope.attached());
  EXPECT_EQ(rope.releasesByExplosion(), 1);
  EXPECT_FALSE(terrain.groundNear(hook, NinjaRope::groundReachInCells * 0.5));
  // Free fall from here on: v changes by g dt a step, exactly.
  const Vec v0 = world.bodies()[size_t(worm)].linearVelocity;
  for (int step = 0; step < 5; ++step) world.step();
  EXPECT_NEAR((world.bodies()[size_t(worm)].linearVelocity - v0 - 5.0 / 60.0 * Vec(0, -9.81)).norm(), 0.0, 1e-12);
  // The outline has a bite out of it where the hook was: fired the same way again, the
  // rope hooks the crater's far side, no nearer than the crater's radius less a cell.
  const Vec from = world.bodies()[size_t(worm)].position;
  if (rope.fire(world, hook - from)) {
    EXPECT_GT((rope.pivots()[0] - hook).norm(), 1.2 - 0.5);
  }
}

}  // namespace
}  // namespace tether

namespace tether {
namespace {

// The built-in level replayed from its timeline (assets/scenes/ninja_rope_terrain.json):
// the worm lands on the flat ground it starts over (its top is the boundary of pixel
// row 34: y = 2.72 m), hooks the ceiling, wraps round the floating rock's corner and
// unwraps, blows the ceiling away at its hook (the rope lets go), flies on the
// parabola, and comes down on the cliff (the top of row 118: y = 9.44 m).
TEST(TerrainRope, ReplaysTheLevelFromItsTimeline) {
  Scene scene = testing::loadBuiltinScene("ninja_rope_terrain");
  auto& world = std::get<World<2>>(scene.world);
  NinjaRope& rope = *findNinjaRope(world);
  const Terrain& terrain = *findTerrain(world);
  const int worm = rope.worm();
  const double r = world.bodies()[size_t(worm)].shape.radius;
  const double dt = world.settings().dt;
  const Vec g = world.settings().gravity;
  double worstStretch = 0.0, worstCorner = 0.0, worstFlight = 0.0, flightTime = 0.0;
  bool released = false;
  Vec releasePosition = Vec::Zero(), releaseVelocity = Vec::Zero();
  double releaseTime = 0.0;
  const int steps = int(std::lround(11.0 / dt));
  for (int step = 0; step < steps; ++step) {
    const bool wasAttached = rope.attached();
    const Vec before = world.bodies()[size_t(worm)].position;
    const Vec velocityBefore = world.bodies()[size_t(worm)].linearVelocity;
    world.step();
    const Body<2>& w = world.bodies()[size_t(worm)];
    if (world.time() < 0.5 - 1e-9) continue;
    if (std::abs(world.time() - 0.5) < 1e-9) {
      EXPECT_NEAR(w.position.y(), 2.72 + r, 0.01) << "at rest on the start's flat ground";
      EXPECT_LT(w.linearVelocity.norm(), 1e-3);
    }
    if (rope.attached()) {
      worstStretch = std::max(worstStretch, (w.position - rope.pivots().back()).norm() - rope.freeLength());
      // Every wrap pivot is a convex corner of the outline, 1 mm out.
      const SegmentChain& outline = terrain.outline();
      for (size_t p = 1; p < rope.pivots().size(); ++p) {
        double nearest = 1e9;
        for (int k = 0; k < outline.segmentCount(); ++k) {
          if (outline.convex[size_t(k)]) nearest = std::min(nearest, (terrain.bitmap().origin + outline.vertices[size_t(k)] - rope.pivots()[p]).norm());
        }
        worstCorner = std::max(worstCorner, nearest);
      }
    }
    if (wasAttached && !rope.attached() && !released) {
      released = true;  // at the start of this step: the flight starts from the state before it
      releaseTime = world.time() - dt;
      releasePosition = before;
      releaseVelocity = velocityBefore;
    }
    if (released && world.time() - releaseTime <= 0.5 + 1e-9) {
      const double t = world.time() - releaseTime;
      worstFlight = std::max(worstFlight, (w.position - (releasePosition + releaseVelocity * t + 0.5 * g * t * t)).norm());
      flightTime = t;
    }
  }
  const Body<2>& w = world.bodies()[size_t(worm)];
  EXPECT_LT(worstStretch, 1e-3);
  EXPECT_GE(rope.wrapsMade(), 1);
  EXPECT_EQ(rope.unwrapsMade(), rope.wrapsMade());
  EXPECT_NEAR(worstCorner, NinjaRope::cornerOffset, 1e-9);
  EXPECT_EQ(terrain.cratersMade(), 1);
  EXPECT_EQ(rope.releasesByExplosion(), 1);
  ASSERT_TRUE(released);
  EXPECT_NEAR(flightTime, 0.5, dt);
  EXPECT_LT(worstFlight, 0.01);
  EXPECT_GT(w.position.x(), 9.44);
  EXPECT_NEAR(w.position.y(), 9.44 + r, 0.01) << "on the cliff";
  // The same scene again gives the same run, bit for bit (craters and wraps included).
  Scene again = testing::loadBuiltinScene("ninja_rope_terrain");
  auto& second = std::get<World<2>>(again.world);
  for (int step = 0; step < steps; ++step) second.step();
  const Body<2>& w2 = second.bodies()[size_t(worm)];
  EXPECT_TRUE(w2.position == w.position && w2.linearVelocity == w.linearVelocity && w2.rotation == w.rotation);
  EXPECT_EQ(findTerrain(second)->bitmap().solid, terrain.bitmap().solid);
  std::printf("terrain level: stretch %.2e m, %d wraps and unwraps at outline corners, released by the crater at t = "
              "%.2f s, flight error %.2e m over %.2f s, ends at (%.2f, %.4f) on the cliff (expected y %.4f)\n",
              worstStretch, rope.wrapsMade(), releaseTime, worstFlight, flightTime, w.position.x(), w.position.y(), 9.44 + r);
}

}  // namespace
}  // namespace tether
