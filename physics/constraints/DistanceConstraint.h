#pragma once
// Distance constraint: a rigid rod of fixed length between an anchor on each body.
//
//   C = |pB - pA| - L                         (one row, an equality)
//   J = [-n, -(rA x n), n, (rB x n)]          n = (pB - pA) / |pB - pA|
//   K = J M^-1 J^T, lambda unbounded (the rod pushes and pulls)
//
// The tutorial's PositionConstraint is this row with the anchors at the centres
// (rA = rB = 0), so that K = mA^-1 + mB^-1. C and J live in AnchorDistance.h.

#include "physics/constraints/AnchorDistance.h"

namespace tether {

template <int D>
class DistanceConstraint final : public AnchorDistanceConstraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  DistanceConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB, double length)
      : AnchorDistanceConstraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA),
                                    std::move(anchorB), length) {}

  const char* typeName() const override { return "distance"; }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    this->buildDistanceRow(bodies, rows[0]);
    rows[0].kind = RowKind::Equality;
  }
};

}  // namespace tether
