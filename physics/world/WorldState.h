#pragma once
// Everything a world's next step depends on that changes as it runs, taken between two
// steps: poses and velocities, the forces controllers set, every constraint's impulses
// (for warm starting) and what a constraint or controller changes in itself (a ninja
// rope's length and pivots), the contacts of the last step (warm starting matches them),
// the solver's own state (a shuffled order's generator), and the clock. A world restored
// from it steps on exactly as the world it was taken from: bit for bit.
//
// What does not change as a world runs (shapes, masses, which constraints join what,
// the settings) is the scene's, and is not here: a state is restored into a world loaded
// from the same scene. Nor is the user's input (a mouse grab, Constraint::userInput):
// a state holds the constraints that are not input, in the world's order, and restoring
// it lets go of a grab (World::restoreState). A history of states keeps the settings
// beside them (WorldHistory.h).

#include <array>
#include <vector>

#include "physics/collision/Collide.h"
#include "physics/constraints/Constraint.h"

namespace tether {

template <int D>
struct BodyState {
  typename Space<D>::Vec position, linearVelocity, force;
  typename Space<D>::Rotation rotation;
  typename Space<D>::Angular angularVelocity, torque;
};

// Numbers a constraint, controller or solver keeps of its own (counts and flags as whole
// numbers, which a double holds exactly).
using OwnState = std::vector<double>;

struct ConstraintState {
  std::array<double, 8> warmStart{};  // lambda of each row at the end of the last substep
  std::array<double, 8> lastStep{};   // the impulse of each row over the last step
  OwnState own;
  bool broken = false;  // a breakable constraint that broke (BreakLimit.h)
};

template <int D>
struct ContactState {
  int bodyA = 0, bodyB = 0, feature = 0;
  typename Space<D>::Vec anchorA, anchorB, normal;  // anchors in each body's frame
  double friction = 0.0, restitution = 0.0;
  std::array<double, 8> warmStart{}, lastStep{};
};

template <int D>
struct WorldState {
  long stepCount = 0;
  double timeBase = 0.0;  // time() = timeBase + (stepCount - stepsAtTimeBase) dt
  long stepsAtTimeBase = 0;
  std::vector<BodyState<D>> bodies;
  std::vector<ConstraintState> constraints;  // the world's, but for its user input
  std::vector<ContactState<D>> contacts;
  std::vector<OwnState> controllers;
  OwnState solver;
};

}  // namespace tether
