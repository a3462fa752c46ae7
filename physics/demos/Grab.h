#pragma once
// Grab<D>: dragging a body with the mouse (as in the Box2D samples and MuJoCo's
// simulate). grab() puts a mouse constraint (MouseConstraint.h) from the cursor to the
// point of the body under it, moveTo() moves its target as the cursor moves, release()
// removes it. The constraint is a row like any other: the solver panel, the trace and the
// state file show it by its name, "grab".
//
// The constraint's body A is a static helper body at the origin (Body::helper: not drawn,
// not in the state file), which the Grab adds to the world when it is made and keeps, so
// anchor A is the target in world coordinates. Make the Grab before the world's first
// saved state (WorldHistory), as that body is part of every state from then on.
//
// A grab is the user's hand, not the world's (Constraint::userInput): a saved state
// leaves it out, and restoring one lets go of it (World::restoreState removes it), so a
// replay from the history is the run as it was. The Grab notices: holding() is then
// false, and moveTo() does nothing until the next grab().
//
// The world is passed to every call (as to the ninja rope's), so a Grab holds no
// reference to a world that may be moved or reloaded; it finds its constraint again by
// its helper body each time.

#include "physics/constraints/MouseConstraint.h"
#include "physics/world/World.h"

namespace tether {

// How a grab pulls: the maximum force, and the spring it pulls with (hertz and damping
// ratio on the grabbed point's effective mass, or stiffness and damping).
struct GrabSettings {
  double maxForce = 1000.0;  // newtons
  SpringStiffness spring{5.0, 0.7, 0.0, 0.0};
};

template <int D>
class Grab {
 public:
  using Vec = typename Space<D>::Vec;
  static constexpr const char* constraintName = "grab";
  static constexpr const char* helperBodyName = "grab target";

  // Adds the helper body, or finds the one an earlier Grab on this world added.
  explicit Grab(World<D>& world);

  // Grabs body at worldPoint (a point on it, world coordinates; anchor B is that point in
  // the body's frame), pulling towards the same point to start with. Lets go of a grab
  // already held. Returns false (and holds nothing) for a static body or an index out of
  // range; throws std::invalid_argument for settings a mouse constraint refuses. Between
  // steps only, as adding a constraint is.
  bool grab(World<D>& world, int body, const Vec& worldPoint, const GrabSettings& settings);
  bool grab(World<D>& world, int body, const Vec& worldPoint, double maxForce, double hertz, double dampingRatio) {
    return grab(world, body, worldPoint, GrabSettings{maxForce, SpringStiffness{hertz, dampingRatio, 0.0, 0.0}});
  }
  // The cursor moved: the target the grabbed point is pulled to, from the next time the
  // rows are built (the next step, or the next substep when called inside a step).
  // Nothing while not holding.
  void moveTo(World<D>& world, const Vec& target);
  // Lets go (removes the constraint; World::removeConstraint says what else moves).
  // Nothing while not holding. Between steps only.
  void release(World<D>& world);

  bool holding(const World<D>& world) const { return constraint(world) != nullptr; }
  // The grab's constraint in the world, or nullptr while not holding.
  const MouseConstraint<D>* constraint(const World<D>& world) const;
  int helperBody() const { return helperBody_; }

 private:
  MouseConstraint<D>* held(const World<D>& world) const;
  int helperBody_ = -1;
};

extern template class Grab<2>;
extern template class Grab<3>;

}  // namespace tether
