// The same scene and settings give bit-identical results run to run, and stepping phase
// by phase gives exactly what step() gives.

#include <gtest/gtest.h>

#include <cstring>

#include "tests/support/SceneFiles.h"

namespace tether {
namespace {

template <int D>
bool bitIdentical(const World<D>& a, const World<D>& b) {
  if (a.bodies().size() != b.bodies().size()) return false;
  for (size_t i = 0; i < a.bodies().size(); ++i) {
    const Body<D>& x = a.bodies()[i];
    const Body<D>& y = b.bodies()[i];
    if (std::memcmp(x.position.data(), y.position.data(), sizeof(double) * D) != 0) return false;
    if (std::memcmp(x.linearVelocity.data(), y.linearVelocity.data(), sizeof(double) * D) != 0) return false;
    if (std::memcmp(&x.rotation, &y.rotation, sizeof x.rotation) != 0) return false;
    if (std::memcmp(&x.angularVelocity, &y.angularVelocity, sizeof x.angularVelocity) != 0) return false;
  }
  for (size_t i = 0; i < a.constraints().size(); ++i) {
    if (a.constraints()[i]->accumulatedImpulse() != b.constraints()[i]->accumulatedImpulse()) return false;
  }
  return true;
}

TEST(Determinism, SameRunTwiceIsBitIdentical) {
  for (const char* id : {"hanging_chain", "seed_rope_bridge", "ninja_rope", "crate_bridge", "newtons_cradle",
                         "newtons_cradle_touching"}) {
    Scene first = testing::loadBuiltinScene(id);
    Scene second = testing::loadBuiltinScene(id);
    std::visit(
        [&](auto& a) {
          auto& b = std::get<std::decay_t<decltype(a)>>(second.world);
          for (int i = 0; i < 300; ++i) {
            a.step();
            b.step();
          }
          EXPECT_TRUE(bitIdentical(a, b)) << id;
        },
        first.world);
  }
}

TEST(Determinism, PhaseByPhaseEqualsStep) {
  Scene stepped = testing::loadBuiltinScene("hanging_chain");
  Scene phased = testing::loadBuiltinScene("hanging_chain");
  World<2>& a = std::get<World<2>>(stepped.world);
  World<2>& b = std::get<World<2>>(phased.world);
  int phases = 0;
  for (int i = 0; i < 100; ++i) {
    a.step();
    do {
      b.advancePhase();
      ++phases;
    } while (!b.atStepStart());
  }
  EXPECT_TRUE(bitIdentical(a, b));
  // 5 phases plus one per iteration, per substep.
  EXPECT_EQ(phases, 100 * (5 + a.settings().solver.iterations));
  EXPECT_EQ(a.stepCount(), b.stepCount());
}


// A sink that only counts: attaching it must not change a single bit of the motion.
class CountingSink final : public TraceSink {
 public:
  void record(const TracePoint&, const RowIterationRecord&) override { ++records; }
  long records = 0;
};

TEST(Determinism, TracingChangesNothing) {
  for (const char* id : {"hanging_chain", "ninja_rope_swing", "ninja_rope", "lift"}) {
    Scene plain = testing::loadBuiltinScene(id);
    Scene traced = testing::loadBuiltinScene(id);
    World<2>& a = std::get<World<2>>(plain.world);
    World<2>& b = std::get<World<2>>(traced.world);
    CountingSink sink;
    b.setTraceSink(&sink);
    for (int i = 0; i < 120; ++i) {
      a.step();
      b.step();
    }
    EXPECT_TRUE(bitIdentical(a, b)) << id;
    const auto& s = b.settings().solver;
    // One record per row per iteration (where the rows stay the same: no contacts coming
    // and going, no relax pass reporting too).
    if (!b.settings().contacts && s.type != "soft-step") {
      EXPECT_EQ(sink.records, 120L * s.substeps * s.iterations * long(b.rows().size())) << id;
    }
    EXPECT_GT(sink.records, 0) << id;
  }
}


// One iteration or one substep at a time, as the solver panel steps, ends exactly where
// whole steps end.
TEST(Determinism, IterationByIterationAndSubstepBySubstepEqualStep) {
  for (int mode = 0; mode < 4; ++mode) {
    // ninja_rope: controllers and contacts run at the start of the step whichever way it is stepped.
    const char* id = mode < 2 ? "ninja_rope_swing" : "ninja_rope";
    Scene stepped = testing::loadBuiltinScene(id);
    Scene inside = testing::loadBuiltinScene(id);
    World<2>& a = std::get<World<2>>(stepped.world);
    World<2>& b = std::get<World<2>>(inside.world);
    auto settings = a.settings();
    settings.solver.substeps = 3;
    a.setSettings(settings);
    b.setSettings(settings);
    long calls = 0;
    for (int i = 0; i < 50; ++i) {
      a.step();
      do {
        if (mode % 2 == 0) b.advanceIteration();
        else b.advanceSubstep();
        ++calls;
      } while (!b.atStepStart());
    }
    EXPECT_TRUE(bitIdentical(a, b)) << id << (mode % 2 == 0 ? " iterations" : " substeps");
    const long expected = mode % 2 == 0 ? 50L * 3 * (settings.solver.iterations + 1 + a.solver().relaxIterations(settings.solver) +
                                                  a.solver().positionIterations(settings.solver)) : 50L * 3;
    EXPECT_EQ(calls, expected);  // each substep: its iterations, relax and position iterations, then the impulses
  }
}

}  // namespace
}  // namespace tether
