#pragma once
// Weld: B is fixed to A, in position and in orientation (all relative motion removed).
// The point rows of a ball-and-socket plus the orientation rows (JointRows.h); the rest
// orientation is the bodies' relative rotation when the weld is made.
//
//   C = [pB - pA ; orientation error],   D + (1 in 2D, 3 in 3D) rows, lambda unbounded

#include "physics/constraints/Constraint.h"
#include "physics/constraints/JointRows.h"

namespace tether {

template <int D>
class WeldConstraint final : public Constraint<D> {
 public:
  using S = Space<D>;
  using Vec = typename S::Vec;

  WeldConstraint(std::string name, std::span<const Body<D>> bodies, int bodyA, int bodyB, Vec anchorA, Vec anchorB)
      : Constraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB)),
        rest_(restRotation(bodies[size_t(bodyA)].rotation, bodies[size_t(bodyB)].rotation)) {}

  const char* typeName() const override { return "weld"; }
  int rowCount() const override { return D + S::angularDimension; }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    Row<D> blank;
    this->startRow(blank);
    writePointRows(bodies, blank, this->anchorA(), this->anchorB(), rows);
    writeOrientationRows(bodies, blank, rest_, rows + D);
  }

 private:
  typename S::Rotation rest_;
};

}  // namespace tether
