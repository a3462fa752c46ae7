#pragma once
// The settings a scene file (or the command line) gives the solver.

#include <string>

namespace tether {

struct SolverSettings {
  std::string type = "gauss-seidel";
  int iterations = 10;    // solver iterations per substep
  int substeps = 1;       // the step dt is split into this many substeps h = dt / substeps
  double beta = 0.1;      // Baumgarte factor: the fraction of C removed per substep
  double slop = 0.0;      // |C| (metres or radians) tolerated before the bias acts
  bool warmStart = true;  // start each substep from the previous substep's lambda
};

}  // namespace tether
