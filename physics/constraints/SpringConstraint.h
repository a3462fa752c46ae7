#pragma once
// Spring: a soft distance between an anchor on each body (Box2D's distance joint with a
// spring). The same C and J as the rigid rod, C = |pB - pA| - L, but soft: the row is
// an implicit spring (RowTargets.h), given either as frequency hertz and damping ratio
// zeta on the row's effective mass (its stiffness then means the same at every mass), or
// as stiffness k (N/m) and damping c (N s/m).

#include "physics/constraints/AnchorDistance.h"
#include "physics/constraints/SpringStiffness.h"

namespace tether {

template <int D>
class SpringConstraint final : public AnchorDistanceConstraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  using Stiffness = SpringStiffness;

  SpringConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB, double length, double hertz,
                   double dampingRatio)
      : SpringConstraint(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB), length,
                         Stiffness{hertz, dampingRatio, 0.0, 0.0}) {}
  SpringConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB, double length, Stiffness stiffness)
      : AnchorDistanceConstraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB), length),
        stiffness_(stiffness) {}

  const char* typeName() const override { return "spring"; }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    this->buildDistanceRow(bodies, rows[0]);
    rows[0].kind = RowKind::Equality;
    setSpring(rows[0], stiffness_);
  }

  // A spring's stretch is what it is for, not a failure: its C (in the trace and the
  // state file) is the stretch, its error 0.
  double positionError(std::span<const Body<D>>) const override { return 0.0; }

  const Stiffness& stiffness() const { return stiffness_; }

 private:
  Stiffness stiffness_;
};

}  // namespace tether
