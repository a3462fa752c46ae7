#pragma once
// The solver panel (Dear ImGui): step one iteration, one substep or one whole step at a
// time; where the solver is (step, substep, phase, iteration); a sortable table of every
// row (constraint, row, C, J v, bias, effective mass, delta lambda, lambda, bounds,
// clamped); and plots against iteration of the residual and of the selected row's
// lambda, for the substep being solved.

#include "physics/world/World.h"
#include "sandbox/panels/SolverLab.h"

namespace tether::sandbox {

struct SolverPanelState {
  bool stepIteration = false;  // requests, for the caller to act on
  bool stepSubstep = false;
  bool stepFrame = false;
  bool toggleRun = false;
  bool running = true;         // shown on the Run/Pause button
  int selectedConstraint = -1; // highlighted in the scene, its lambda as a force arrow
};

template <int D>
void drawSolverPanel(const World<D>& world, const SolverLab& lab, SolverPanelState& state);

}  // namespace tether::sandbox
