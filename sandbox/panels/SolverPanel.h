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

// Where the panel goes: docked in a rectangle it fills (the window's bottom dock; it may
// be folded to its title bar: `folded` says so after the call), or floating where it first
// appears (snapshots draw it so, at the bottom left).
struct PanelPlacement {
  bool docked = false;
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;  // docked: the rectangle
  bool folded = false;                                      // out: the dock is folded
};

template <int D>
void drawSolverPanel(const World<D>& world, const SolverLab& lab, SolverPanelState& state,
                     PanelPlacement& placement);
template <int D>
void drawSolverPanel(const World<D>& world, const SolverLab& lab, SolverPanelState& state) {
  PanelPlacement floating;
  drawSolverPanel(world, lab, state, floating);
}

}  // namespace tether::sandbox
