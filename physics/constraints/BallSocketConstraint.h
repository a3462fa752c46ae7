#pragma once
// Ball-and-socket joint: an anchor on each body held at the same world point. The bodies
// turn freely about it (the tutorial's ragdoll joint: 3 positional DOF removed in 3D,
// 2 in 2D, where it is a revolute joint).
//
//   C = pB - pA  (a vector: one row per world axis e_k, C_k = e_k . (pB - pA))
//   J_k = [-e_k, -(rA x e_k), e_k, (rB x e_k)]
//   lambda unbounded

#include "physics/constraints/Constraint.h"

namespace tether {

template <int D>
class BallSocketConstraint final : public Constraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  BallSocketConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB);

  const char* typeName() const override { return "ball_socket"; }
  int rowCount() const override { return D; }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override;
  void evaluate(std::span<const Body<D>> bodies, double* C) const override;
};

}  // namespace tether
