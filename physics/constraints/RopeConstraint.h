#pragma once
// Rope: a maximum distance between an anchor on each body (the Worms ninja rope).
//
//   C = |pB - pA| - Lmax <= 0                 (one row, an inequality)
//   J = [-n, -(rA x n), n, (rB x n)]          the same J as the rigid rod
//   lambda <= 0                               a rope pulls, it never pushes
//
// A slack rope (C < 0) still has its row: the solver treats it speculatively (the bodies
// may close at most the slack in one step), so that a rope that snaps taut within a step
// is caught in that step, and a rope that stays slack gets lambda = 0 from the clamp.

#include "physics/constraints/Constraint.h"

namespace tether {

template <int D>
class RopeConstraint final : public Constraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  RopeConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB,
                 double maxLength);

  const char* typeName() const override { return "rope"; }
  int rowCount() const override { return 1; }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override;
  void evaluate(std::span<const Body<D>> bodies, double* C) const override;
  // Only a stretched rope is in error: max(C, 0).
  double positionError(std::span<const Body<D>> bodies) const override;

  double maxLength() const { return maxLength_; }
  void setMaxLength(double maxLength) { maxLength_ = maxLength; }

 private:
  Vec anchorA_;
  Vec anchorB_;
  double maxLength_;
};

}  // namespace tether
