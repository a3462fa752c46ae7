#pragma once
// Distance constraint: a rigid rod of fixed length between an anchor on each body.
//
//   C = |pB - pA| - L                         (one row, an equality)
//   J = [-n, -(rA x n), n, (rB x n)]          n = (pB - pA) / |pB - pA|
//   K = J M^-1 J^T, lambda unbounded (the rod pushes and pulls)
//
// The tutorial's PositionConstraint is this row with the anchors at the centres
// (rA = rB = 0), so that K = mA^-1 + mB^-1.

#include "physics/constraints/Constraint.h"

namespace tether {

template <int D>
class DistanceConstraint final : public Constraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  DistanceConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB,
                     double length);

  const char* typeName() const override { return "distance"; }
  int rowCount() const override { return 1; }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override;
  void evaluate(std::span<const Body<D>> bodies, double* C) const override;

  double length() const { return length_; }
  const Vec& anchorA() const { return anchorA_; }
  const Vec& anchorB() const { return anchorB_; }

 private:
  Vec anchorA_;
  Vec anchorB_;
  double length_;
};

}  // namespace tether
