// Gauss-Seidel's colour order (RowColouring.h): the rows of one colour share no moving
// body, the colouring is kept while the rows' bodies are, and the sweep colour by colour
// converges to the exact solution of the rows (ExactRowSolve) as every order does.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "physics/solvers/ExactRowSolve.h"
#include "physics/solvers/RowColouring.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using testing::addBody;
using testing::addRod;
using testing::advanceTo;
using testing::settingsWith;
using Vec = Eigen::Vector2d;

WorldSettings<2> colourSettings(int iterations) {
  auto settings = settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, iterations, 0.1, false);
  settings.solver.order = RowOrder::Colour;
  return settings;
}

// Colours the rows (one unit each, as Gauss-Seidel's sweep does); whether it coloured again.
bool colourRows(RowColouring<2>& colouring, std::span<const Row<2>> rows, std::span<const Body<2>> bodies) {
  std::vector<int> pattern;
  RowColouring<2>::patternOf(rows, pattern);
  return colouring.update(std::span<const int>(pattern), bodies);
}

// A binary tree of point masses on rods hanging from a static root, `depth` levels.
World<2> hangingTree(int depth) {
  World<2> world(colourSettings(8));
  std::vector<int> level = {addBody<2>(world, "root", Shape<2>::point(), Vec::Zero(), 0.0)};
  for (int d = 1; d <= depth; ++d) {
    std::vector<int> next;
    for (size_t k = 0; k < level.size(); ++k) {
      const Vec parent = world.bodies()[size_t(level[k])].position;
      for (double side : {-1.0, 1.0}) {
        const Vec at = parent + Vec(side * std::ldexp(1.0, depth - d), -1.0);
        const int child = addBody<2>(world, "n" + std::to_string(world.bodies().size()), Shape<2>::point(), at, 1.0);
        addRod(world, level[k], child, (at - parent).norm());
        next.push_back(child);
      }
    }
    level = next;
  }
  return world;
}

// A side x side grid of point masses joined by rods to their right and lower
// neighbours, its top row static (no rod joins two static bodies).
World<2> hangingGrid(int side, int iterations) {
  World<2> world(colourSettings(iterations));
  auto at = [side](int x, int y) { return 1 + y * side + x; };
  addBody<2>(world, "unused", Shape<2>::point(), Vec(-5.0, 5.0), 0.0);
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      addBody<2>(world, "p" + std::to_string(x) + "_" + std::to_string(y), Shape<2>::point(), Vec(x, -y), y == 0 ? 0.0 : 1.0);
    }
  }
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      if (x + 1 < side && y > 0) addRod(world, at(x, y), at(x + 1, y), 1.0);
      if (y + 1 < side) addRod(world, at(x, y), at(x, y + 1), 1.0);
    }
  }
  return world;
}

// The rows of every colour share no moving body; every row is in the order once, the
// colours in increasing order, each colour's rows in row order; colourCount() colours
// hold rows; and with PinnedUnits::LastColours (Box2D's two ranges) every row with one
// moving body comes after every row between two moving bodies.
void expectProperColouring(const World<2>& world, const std::string& what, PinnedUnits pinned) {
  RowColouring<2> colouring(pinned);
  ASSERT_TRUE(colourRows(colouring, world.rows(), world.bodies()));
  EXPECT_EQ(colouring.overflowCount(), 0) << what;
  const auto order = colouring.order();
  ASSERT_EQ(order.size(), world.rows().size()) << what;
  std::set<int> seen(order.begin(), order.end());
  EXPECT_EQ(seen.size(), order.size()) << what;
  std::vector<std::set<int>> bodiesOfColour(size_t(RowColouring<2>::maxColours));
  std::set<int> coloursUsed;
  bool pinSeen = false;  // a row with one moving body swept already
  for (size_t k = 0; k < order.size(); ++k) {
    const int colour = colouring.colourOf(size_t(order[k]));
    ASSERT_LT(colour, RowColouring<2>::maxColours) << what;
    coloursUsed.insert(colour);
    if (k > 0) {
      const int before = colouring.colourOf(size_t(order[k - 1]));
      EXPECT_TRUE(before < colour || (before == colour && order[k - 1] < order[k])) << what;
    }
    const Row<2>& row = world.rows()[size_t(order[k])];
    const bool onePinned = world.bodies()[size_t(row.bodyA)].isStatic() != world.bodies()[size_t(row.bodyB)].isStatic();
    if (pinned == PinnedUnits::LastColours) {
      EXPECT_TRUE(onePinned || !pinSeen) << what << ": row " << order[k] << " between moving bodies after a pinned row";
    }
    pinSeen = pinSeen || onePinned;
    for (int body : {row.bodyA, row.bodyB}) {
      if (world.bodies()[size_t(body)].isStatic()) continue;
      EXPECT_TRUE(bodiesOfColour[size_t(colour)].insert(body).second)
          << what << ": body " << body << " twice in colour " << colour;
    }
  }
  EXPECT_EQ(int(coloursUsed.size()), colouring.colourCount()) << what;
  // Unchanged rows keep their colouring.
  EXPECT_FALSE(colourRows(colouring, world.rows(), world.bodies())) << what;
}

TEST(RowColouring, RowsOfAColourShareNoMovingBody) {
  World<2> chain = testing::hangingChain<2>(30, 0.5, 1.0, colourSettings(8));
  chain.step();
  for (PinnedUnits pinned : {PinnedUnits::LowestColour, PinnedUnits::LastColours}) expectProperColouring(chain, "chain", pinned);
  RowColouring<2> chainColouring;
  colourRows(chainColouring, chain.rows(), chain.bodies());
  EXPECT_EQ(chainColouring.colourCount(), 2);  // rods alternate
  RowColouring<2> pinsLast(PinnedUnits::LastColours);
  colourRows(pinsLast, chain.rows(), chain.bodies());
  EXPECT_EQ(pinsLast.colourCount(), 3);  // and the pin to the root has a colour of its own
  EXPECT_EQ(pinsLast.order().back(), 0);

  World<2> tree = hangingTree(5);
  tree.step();
  for (PinnedUnits pinned : {PinnedUnits::LowestColour, PinnedUnits::LastColours}) expectProperColouring(tree, "tree", pinned);

  World<2> grid = hangingGrid(6, 8);
  grid.step();
  for (PinnedUnits pinned : {PinnedUnits::LowestColour, PinnedUnits::LastColours}) expectProperColouring(grid, "grid", pinned);

  for (const char* id : {"crate_bridge", "newtons_cradle", "windmill"}) {
    Scene scene = testing::loadBuiltinScene(id);
    std::visit(
        [&](auto& world) {
          if constexpr (std::is_same_v<std::decay_t<decltype(world)>, World<2>>) {
            for (int i = 0; i < 60; ++i) world.step();
            if (std::string(id) == "crate_bridge") {
              EXPECT_FALSE(world.contacts().empty()) << id;
            }
            for (PinnedUnits pinned : {PinnedUnits::LowestColour, PinnedUnits::LastColours}) expectProperColouring(world, id, pinned);
          }
        },
        scene.world);
  }
}

// The pattern changes (a row joins other bodies, a body becomes static): coloured again.
TEST(RowColouring, ColoursAgainWhenTheRowsBodiesChange) {
  World<2> chain = testing::hangingChain<2>(6, 0.5, 1.0, colourSettings(8));
  chain.step();
  std::vector<Row<2>> rows(chain.rows().begin(), chain.rows().end());
  std::vector<Body<2>> bodies(chain.bodies().begin(), chain.bodies().end());
  RowColouring<2> colouring;
  EXPECT_TRUE(colourRows(colouring, rows, bodies));
  EXPECT_FALSE(colourRows(colouring, rows, bodies));
  rows[3].bodyB = 1;  // row 3 now joins bodies 3 and 1
  EXPECT_TRUE(colourRows(colouring, rows, bodies));
  EXPECT_FALSE(colourRows(colouring, rows, bodies));
  bodies[2].makeStatic();
  EXPECT_TRUE(colourRows(colouring, rows, bodies));
  rows.pop_back();  // a row gone
  EXPECT_TRUE(colourRows(colouring, rows, bodies));
}

// ||lambda - exact|| / ||exact|| after each of `iterations` colour-order iterations of
// the first substep, exact from ExactRowSolve at the start of the solve.
std::vector<double> relativeErrors(World<2>& world, int iterations) {
  advanceTo(world, StepPhase::SolveIteration);
  ExactRowSolve<2> exact;
  std::vector<double> lambda;
  EXPECT_TRUE(exact.solve(world.rows(), world.bodies(), lambda));
  double norm = 0.0;
  for (double l : lambda) norm += l * l;
  std::vector<double> errors;
  for (int i = 0; i < iterations; ++i) {
    world.advanceIteration();
    double gap = 0.0;
    for (size_t r = 0; r < lambda.size(); ++r) gap += std::pow(world.rows()[r].lambda - lambda[r], 2);
    errors.push_back(std::sqrt(gap / norm));
  }
  return errors;
}

// Relative error falling with the iterations, to round-off (a chain converges slowly:
// Gauss-Seidel's error on it shrinks by about 1 - (pi / 2N)^2 per iteration).
TEST(RowColouring, ColourOrderConvergesToTheExactSolution) {
  World<2> chain = testing::hangingChain<2>(10, 0.5, 1.0, colourSettings(1200));
  World<2> grid = hangingGrid(5, 1200);
  for (auto* world : {&chain, &grid}) {
    const std::vector<double> errors = relativeErrors(*world, 1200);
    const std::string what = world == &chain ? "chain at rest" : "grid";
    for (size_t i = 4; i < 1024; i *= 4) {  // falling until it reaches round-off
      EXPECT_TRUE(errors[4 * i - 1] < errors[i - 1] || errors[i - 1] < 1e-14) << what << " after " << i;
    }
    EXPECT_LT(errors.back(), 1e-10) << what;
  }
}

// The colour order's untraced sweep runs on the compact rows (HotRow.h), the traced one
// on the Rows: the same bits either way.
TEST(RowColouring, TracedAndUntracedSweepsAgreeToTheBit) {
  struct Sink final : TraceSink {
    void record(const TracePoint&, const RowIterationRecord&) override { ++records; }
    long records = 0;
  } sink;
  auto run = [&](bool traced) {
    Scene scene = testing::loadBuiltinScene("crate_bridge");
    auto& world = std::get<World<2>>(scene.world);
    auto settings = world.settings();
    settings.solver.order = RowOrder::Colour;
    world.setSettings(settings);
    if (traced) world.setTraceSink(&sink);
    for (int i = 0; i < 120; ++i) world.step();
    std::vector<double> state;
    for (const Body<2>& body : world.bodies()) {
      state.insert(state.end(), {body.position.x(), body.position.y(), body.rotation, body.linearVelocity.x(),
                                 body.linearVelocity.y(), body.angularVelocity});
    }
    return state;
  };
  EXPECT_EQ(run(false), run(true));
  EXPECT_GT(sink.records, 0);
}

}  // namespace
}  // namespace tether
