// Inside the solver: what the trace reports, checked against the algebra of sequential
// impulses rather than against the solver's own numbers.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using testing::addBody;
using testing::advanceTo;
using testing::settingsWith;

class RecordingSink final : public TraceSink {
 public:
  void record(const TracePoint& where, const RowIterationRecord& row) override { records.push_back({where, row}); }
  struct Entry {
    TracePoint where;
    RowIterationRecord row;
  };
  std::vector<Entry> records;
};

// lambda after the iterations = lambda after the warm start + the sum of the deltas.
TEST(Trace, AccumulatedLambdaIsWarmStartPlusTheDeltas) {
  World<2> world = testing::hangingChain<2>(8, 0.5, 1.0, settingsWith<2>({0.3, -9.81}, 1.0 / 60.0, 6));
  for (int i = 0; i < 30; ++i) world.step();  // warm start lambdas are not zero now
  RecordingSink sink;
  world.setTraceSink(&sink);
  advanceTo(world, StepPhase::SolveIteration);  // rows built, warm start applied
  std::vector<double> start;
  for (const Row<2>& row : world.rows()) start.push_back(row.lambda);
  advanceTo(world, StepPhase::IntegratePositions);
  std::vector<double> sum = start;
  for (const auto& entry : sink.records) sum[size_t(entry.row.row)] += entry.row.deltaLambda;
  ASSERT_EQ(sink.records.size(), 6u * world.rows().size());
  for (size_t r = 0; r < world.rows().size(); ++r) {
    EXPECT_NE(start[r], 0.0);
    EXPECT_NEAR(world.rows()[r].lambda, sum[r], 1e-12 * std::abs(sum[r]));
  }
}

// One row alone: Gauss-Seidel solves it exactly in one iteration, J v + b = 0 after it,
// with delta lambda = -m_eff (J v + b) from the row's own J, M and b.
TEST(Trace, AnIsolatedRowConvergesInOneIteration) {
  World<2> world(settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 3));
  const int pin = addBody<2>(world, "pin", Shape<2>::point(), {0.0, 0.0}, 0.0);
  const int bob = addBody<2>(world, "bob", Shape<2>::sphere(0.1), {0.8, -0.6}, 2.0);
  testing::addRod<2>(world, pin, bob, 1.1);  // stretched by 0.1: a bias to remove
  world.bodies();
  RecordingSink sink;
  world.setTraceSink(&sink);
  world.step();
  ASSERT_EQ(sink.records.size(), 3u);
  const RowIterationRecord& first = sink.records[0].row;
  // The rod along (0.8, -0.6); the bob falls with g h: J v = n . v = 0.6 g h.
  const double h = 1.0 / 60.0, g = 9.81;
  EXPECT_NEAR(first.jvBefore, 0.6 * g * h, 1e-12);
  EXPECT_NEAR(first.C, 1.0 - 1.1, 1e-12);
  EXPECT_NEAR(first.bias, 0.1 * (-0.1) / h, 1e-12);  // b = beta C / h
  EXPECT_NEAR(first.effectiveMass, 2.0, 1e-12);       // 1 / (1/m), a pin does not move
  EXPECT_NEAR(first.deltaLambda, -2.0 * (first.jvBefore + first.bias), 1e-12);
  EXPECT_NEAR(first.jvAfter + first.bias, 0.0, 1e-12);
  for (size_t i = 1; i < sink.records.size(); ++i) EXPECT_NEAR(sink.records[i].row.deltaLambda, 0.0, 1e-12);
}

// On a chain every sweep passes information one link further and Gauss-Seidel
// converges (K is symmetric positive definite): the residual max |J v + b| falls, slowly
// for a long chain, since its condition number grows with the square of its length.
TEST(Trace, ChainResidualFallsWithIterations) {
  World<2> world = testing::hangingChain<2>(8, 0.5, 1.0, settingsWith<2>({4.0, -9.81}, 1.0 / 60.0, 200, 0.1, false));
  advanceTo(world, StepPhase::SolveIteration);
  std::vector<double> residual;
  for (int k = 0; k < 200; ++k) {
    world.advancePhase();
    residual.push_back(maxVelocityResidual(world));
  }
  EXPECT_LT(residual[9], 0.5 * residual[0]);
  EXPECT_LT(residual[49], 0.5 * residual[9]);
  EXPECT_LT(residual[199], 1e-3 * residual[0]);
}

// A rope only pulls: its lambda stays on one side of zero (lambda <= 0 here), in every
// iteration, including while it is slack.
TEST(Trace, RopeLambdaNeverChangesSign) {
  Scene scene = testing::loadBuiltinScene("ninja_rope_swing");
  World<2>& world = std::get<World<2>>(scene.world);
  RecordingSink sink;
  world.setTraceSink(&sink);
  for (int i = 0; i < 300; ++i) world.step();
  bool pulled = false;
  for (const auto& entry : sink.records) {
    ASSERT_LE(entry.row.lambda, 0.0);
    EXPECT_EQ(entry.row.upper, 0.0);
    pulled |= entry.row.lambda < 0.0;
  }
  EXPECT_TRUE(pulled);
}

// Where each record says it is: steps from 1, iterations from 1 within each substep.
TEST(Trace, RecordsCountStepsSubstepsAndIterations) {
  World<2> world = testing::hangingChain<2>(3, 0.5, 1.0, settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 4, 0.1, true, 2));
  RecordingSink sink;
  world.setTraceSink(&sink);
  for (int i = 0; i < 5; ++i) world.step();
  ASSERT_EQ(sink.records.size(), 5u * 2u * 4u * 3u);
  size_t n = 0;
  for (long step = 1; step <= 5; ++step)
    for (int substep = 0; substep < 2; ++substep)
      for (int iteration = 1; iteration <= 4; ++iteration)
        for (int row = 0; row < 3; ++row, ++n) {
          EXPECT_EQ(sink.records[n].where.step, step);
          EXPECT_EQ(sink.records[n].where.substep, substep);
          EXPECT_EQ(sink.records[n].where.iteration, iteration);
          EXPECT_EQ(sink.records[n].row.row, row);
        }
}

}  // namespace
}  // namespace tether
