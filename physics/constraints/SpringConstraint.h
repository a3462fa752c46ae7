#pragma once
// Spring: a soft distance between an anchor on each body (Box2D's distance joint with a
// spring). The same C and J as the rigid rod, C = |pB - pA| - L, but soft: the row is
// an implicit spring of frequency hertz and damping ratio zeta on the row's effective
// mass (RowTargets.h), so its stiffness means the same at every mass and step rate.

#include "physics/constraints/AnchorDistance.h"

namespace tether {

template <int D>
class SpringConstraint final : public AnchorDistanceConstraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  SpringConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB, double length, double hertz,
                   double dampingRatio)
      : AnchorDistanceConstraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB), length),
        hertz_(hertz),
        dampingRatio_(dampingRatio) {}

  const char* typeName() const override { return "spring"; }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    this->buildDistanceRow(bodies, rows[0]);
    rows[0].kind = RowKind::Equality;
    rows[0].hertz = hertz_;
    rows[0].dampingRatio = dampingRatio_;
  }

  // A spring's stretch is what it is for, not a failure: its C (in the trace and the
  // state file) is the stretch, its error 0.
  double positionError(std::span<const Body<D>>) const override { return 0.0; }

  double hertz() const { return hertz_; }
  double dampingRatio() const { return dampingRatio_; }

 private:
  double hertz_, dampingRatio_;
};

}  // namespace tether
