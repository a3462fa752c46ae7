#pragma once
// The scenes `sandbox bench` measures: the peer scenes P1 to P4 and the hard cases of
// the project's hard-case list (stretched chain, long hanging chains, mass ratios, heavy
// and hanging ropes, the loaded bridge, a large time step, pendulum energy, a joint
// grid, a welded cantilever and the AVBD paper's stiff rod, springs of very different
// stiffness, the AVBD paper's stack of rising mass on contacts, Newton's cradle).
//
// Each case is an ordinary scene file (JSON, the same format as assets/scenes/): the
// bench writes it into its output folder, so that `sandbox run DIR/scenes/ID.json`
// repeats any line of the bench's CSV. The peer scenes are built as the peers' own
// benchmarks build them: links are boxes joined by pin joints at their ends.

#include <Eigen/Core>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tether::sandbox {

// What a case's plot and summary rank by.
enum class BenchMetric {
  JointErrorOverRun,  // max over steps of the largest joint error (m)
  JointErrorAtEnd,    // the largest joint error at the end (m): for scenes that start violated
  EnergyDrift,        // |E_end - E_0| / max(|E_0|, largest kinetic energy): undamped scenes
  EquilibriumAtEnd,   // the largest distance of a body from its exact rest position at the
                      // end (m): a stack on contacts that sinks, slides or topples
};

const char* metricName(BenchMetric metric);

struct BenchCase {
  std::string id;         // also the scene file's name, DIR/scenes/ID.json
  std::string title;      // for plots and the summary
  std::string reference;  // where the case comes from (P2, case 3, ...)
  nlohmann::json scene;   // the scene file
  BenchMetric metric = BenchMetric::JointErrorOverRun;
  // The exact rest position of every body, in scene order: the start, when the scene
  // starts at rest in its exact equilibrium, or given (empty: none is known). The bench
  // reports the largest distance of a body from it at the end.
  bool startsAtEquilibrium = false;
  std::vector<Eigen::Vector3d> equilibrium;
  bool quick = false;       // part of `--quick`
  bool shortSweep = false;  // a large scene: the sweep of `--quick` (fewer, cheaper points)
};

// Every case, in the order the bench runs them. Throws CommandError when a built-in scene
// the catalogue uses cannot be read.
std::vector<BenchCase> benchCases();

// P2 and case 3: links of 0.5 x 0.1 m and 1 kg lying along +x from a static pin at the
// origin, joined end to end by pin joints, released from rest. Also the scaling runs.
nlohmann::json pinnedChainScene(int links, double dt, double duration);

}  // namespace tether::sandbox
