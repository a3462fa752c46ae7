#pragma once
// The settings a scene file (or the command line) gives the solver. Each solver reads
// the ones that concern it; the rest are ignored.

#include <string>

namespace tether {

// The most a scene file or the command line may ask for: beyond them a step takes longer
// than anyone waits for, and a typo (1e9 iterations) would hang the program.
constexpr int maxIterations = 10'000;
constexpr int maxSubsteps = 10'000;
constexpr int maxPositionIterations = 1'000;

struct SolverSettings {
  std::string type = "gauss-seidel";
  int iterations = 10;    // solver iterations per substep
  int substeps = 1;       // the step dt is split into this many substeps h = dt / substeps
  double beta = 0.1;      // Baumgarte factor: the fraction of C removed per substep
  double slop = 0.0;      // |C| (metres or radians) tolerated before the bias acts
  bool warmStart = true;  // start each substep from the previous substep's lambda
  // How position error is fed back: "baumgarte" (beta, slop), "none", or "position"
  // (no bias; nonlinear Gauss-Seidel position iterations after the positions move).
  std::string stabilisation = "baumgarte";
  int positionIterations = 3;     // with "position" stabilisation
  // direct: after the positions move, Newton steps that project them onto C(x) = 0 (at
  // most DirectSolver::maxNewtonSteps of them; off to watch the velocity solve drift)
  bool projectPositions = true;
  bool accumulate = true;         // clamp the accumulated lambda (off: clamp each increment);
                                  // every iterative solver but the tutorial's (RowUpdate.h)
  std::string order = "forward";  // gauss-seidel: forward, reverse, shuffled or colour
  unsigned seed = 1;              // gauss-seidel, shuffled order
  double relaxation = 0.5;        // jacobi: omega, the fraction of each row's update applied
  double hertz = 60.0;            // soft-step: stiffness of the soft constraint
  double dampingRatio = 1.0;      // soft-step: its damping ratio zeta
  double compliance = 0.0;        // xpbd: alpha, metres per newton (0: rigid)
};

}  // namespace tether
