#pragma once
// Mouse constraint: a point on body B pulled towards a target that moves (the cursor),
// softly and with a maximum force, so that dragging a body by the mouse tugs it along
// like a spring on an elastic and never tears a joint apart (Box2D's mouse joint; Catto,
// "Soft Constraints", GDC 2011).
//
// Body A is a static helper body at the origin, unrotated (Grab.h makes it), so anchor A
// is the target itself, in world coordinates. The rows are the point rows of the
// ball-and-socket joint (JointRows.h), one per world axis e_k:
//
//   C_k = e_k . (pB - target)
//   J_k = [-e_k, -(rA x e_k), e_k, (rB x e_k)]       (A is static: only B's blocks act)
//
// soft, as a spring k and damper c on each row (SpringStiffness.h: hertz and damping
// ratio, or stiffness and damping; RowTargets.h turns them into gamma and b), and bounded
// by the maximum force F: each row's impulse in a substep of length h is
//
//   |lambda_k| <= F h / sqrt(D)
//
// so the whole impulse, |lambda| = sqrt(sum lambda_k^2) <= F h, never pulls harder than
// F (the box inside the ball: along one axis the pull tops out at F / sqrt(D), along a
// diagonal at F). The bounds are given as forces (Row::boundsAreForces) and RowTargets.h
// makes them impulses, as it does a motor's.
//
// A body at rest on the target carries its weight on the spring: lambda = k C h = -m g h,
// so it hangs m g / k below the target (with stiffness k given; m g / (m omega^2) with
// hertz).

#include <cmath>
#include <limits>
#include <stdexcept>

#include "physics/constraints/Constraint.h"
#include "physics/constraints/JointRows.h"
#include "physics/constraints/SpringStiffness.h"

namespace tether {

template <int D>
class MouseConstraint final : public Constraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  // target: world point; anchorB: the grabbed point in B's frame; maxForce in newtons
  // (infinity: no limit). Throws std::invalid_argument for a force that is not positive
  // or a spring that is not soft (a mouse constraint is a spring by design).
  MouseConstraint(std::string name, int helperBody, int body, const Vec& target, Vec anchorB, double maxForce,
                  const SpringStiffness& spring)
      : Constraint<D>(std::move(name), helperBody, body, target, std::move(anchorB)), spring_(spring) {
    setMaxForce(maxForce);
    if (!spring.soft() || !(spring.hertz >= 0.0) || !(spring.stiffness >= 0.0) || !std::isfinite(spring.hertz) ||
        !std::isfinite(spring.stiffness)) {
      throw std::invalid_argument("mouse constraint '" + this->name() +
                                  "': expected a positive hertz or a positive stiffness");
    }
    if (!(spring.dampingRatio >= 0.0) || !(spring.damping >= 0.0) || !std::isfinite(spring.dampingRatio) ||
        !std::isfinite(spring.damping)) {
      throw std::invalid_argument("mouse constraint '" + this->name() + "': expected a damping of 0 or more");
    }
  }

  const char* typeName() const override { return "mouse"; }
  int rowCount() const override { return D; }

  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    Row<D> blank;
    this->startRow(blank);
    setSpring(blank, spring_);
    const double limit = maxForce_ / std::sqrt(double(D));  // per row, so the vector stays within F
    blank.lower = -limit;
    blank.upper = limit;
    blank.boundsAreForces = true;
    writePointRows(bodies, blank, target(), this->anchorB(), rows);
  }

  // The grab trailing the cursor is what it is for, not a failure (as a spring's
  // stretch): its C (the trace, the solver panel) is the offset, its error 0.
  double positionError(std::span<const Body<D>>) const override { return 0.0; }

  // The target moves between steps (the cursor): the helper body sits at the origin,
  // unrotated, so the target is anchor A.
  const Vec& target() const { return this->anchorA(); }
  void setTarget(const Vec& target) { this->setAnchorA(target); }

  double maxForce() const { return maxForce_; }
  void setMaxForce(double maxForce) {
    if (!(maxForce > 0.0)) {
      throw std::invalid_argument("mouse constraint '" + this->name() + "': expected a positive maximum force");
    }
    maxForce_ = maxForce;
  }
  const SpringStiffness& spring() const { return spring_; }

  // What changes as a world runs: the target and the maximum force.
  void saveOwnState(std::vector<double>& out) const override {
    for (int k = 0; k < D; ++k) out.push_back(target()[k]);
    out.push_back(maxForce_);
  }
  void restoreOwnState(std::span<const double> in) override {
    if (in.size() != size_t(D) + 1 || !(in[size_t(D)] > 0.0)) {
      throw std::invalid_argument("mouse constraint '" + this->name() + "': a saved state of " + std::to_string(D + 1) +
                                  " numbers expected (the target, a positive maximum force)");
    }
    Vec target;
    for (int k = 0; k < D; ++k) target[k] = in[size_t(k)];
    setTarget(target);
    maxForce_ = in[size_t(D)];
  }

 private:
  SpringStiffness spring_;
  double maxForce_ = std::numeric_limits<double>::infinity();
};

}  // namespace tether
