// Every built-in scene under every solver stays within the bound the README's solver
// table states for it. The reference is the constraint itself (C = 0: a rigid joint has
// no error); the bound is how far each solver is measured to leave it, max |C| over the
// run and rms |C| at the end, from the same code that writes the README's table
// (`sandbox run SCENE --compare all`, SolverComparison.h). A solver that gets worse on
// any scene, or diverges where it did not, fails here; one that gets better passes (and
// the table and tests/data/solver_bounds.txt are recorded again:
//   TETHER_RECORD_SOLVER_BOUNDS=tests/data/solver_bounds.txt build/tests/sandbox_tests
//     --gtest_filter='SolverBounds.*'
// then the README's table from `sandbox run SCENE --compare all` for every scene).

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "physics/solvers/SolverFactory.h"
#include "sandbox/commands/SolverComparison.h"
#include "tests/support/SceneFiles.h"

namespace tether {
namespace {

struct Bound {
  double maxError = 0.0, finalRms = 0.0;
  int diverged = 0;  // the table records a blow-up (a failure the README shows)
};

// A measured error may exceed its recorded value by a quarter (and round-off): other
// compilers and libraries order the arithmetic differently, and chaotic scenes amplify it.
bool within(double measured, double recorded) { return measured <= 1.25 * recorded + 1e-9; }

TEST(SolverBounds, EveryBuiltinSceneStaysWithinItsBoundUnderEverySolver) {
  const std::string path = std::string(TETHER_TEST_DATA_DIR) + "/solver_bounds.txt";
  const char* record = std::getenv("TETHER_RECORD_SOLVER_BOUNDS");
  std::map<std::string, Bound> bounds;
  if (!record) {
    std::ifstream file(path);
    ASSERT_TRUE(file) << "cannot read " << path;
    for (std::string line; std::getline(file, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      std::string scene, solver;
      Bound bound;
      fields >> scene >> solver >> bound.maxError >> bound.finalRms >> bound.diverged;
      bounds[scene + " " + solver] = bound;
    }
  }
  std::ofstream out;
  if (record) {
    out.open(record);
    out << "# scene solver max|C|_over_run rms|C|_at_end diverged (tests/sandbox/SolverBoundsTest.cpp)\n";
    out.precision(3);
  }
  for (const std::string& scene : testing::builtinSceneIds()) {
    const auto runs = sandbox::compareSolvers(scene, sandbox::SimulationOptions{}, availableSolvers());
    for (const sandbox::SolverRunSummary& run : runs) {
      const std::string key = scene + " " + run.solver;
      if (record) {
        out << key << " " << run.maxError << " " << run.finalRmsError << " " << (run.diverged ? 1 : 0) << "\n";
        continue;
      }
      const auto found = bounds.find(key);
      ASSERT_NE(found, bounds.end()) << key << ": no recorded bound (record the file again)";
      if (found->second.diverged) continue;  // the recorded failure; its numbers are the blow-up's
      EXPECT_FALSE(run.diverged) << key;
      EXPECT_TRUE(within(run.maxError, found->second.maxError))
          << key << ": max |C| over the run " << run.maxError << ", the table's " << found->second.maxError;
      EXPECT_TRUE(within(run.finalRmsError, found->second.finalRms))
          << key << ": rms |C| at the end " << run.finalRmsError << ", the table's " << found->second.finalRms;
    }
  }
  if (record) GTEST_SKIP() << "recorded " << record;
}

}  // namespace
}  // namespace tether
