#pragma once
// Orientation: B keeps its orientation relative to A, positions free (the tutorial's
// first further-work item: between neighbouring links of a rope bridge, twisting one
// link turns the next, so a twist spreads along the bridge). Optionally soft: with
// hertz > 0 the rows are springs (RowTargets.h) and the twist travels as a wave.
//
//   C = orientation error (JointRows.h),  1 row in 2D, 3 in 3D

#include "physics/constraints/Constraint.h"
#include "physics/constraints/JointRows.h"

namespace tether {

template <int D>
class OrientationConstraint final : public Constraint<D> {
 public:
  using S = Space<D>;
  using Vec = typename S::Vec;

  OrientationConstraint(std::string name, std::span<const Body<D>> bodies, int bodyA, int bodyB, double hertz,
                        double dampingRatio)
      : Constraint<D>(std::move(name), bodyA, bodyB, S::zeroVec(), S::zeroVec()),
        rest_(restRotation(bodies[size_t(bodyA)].rotation, bodies[size_t(bodyB)].rotation)),
        hertz_(hertz),
        dampingRatio_(dampingRatio) {}

  const char* typeName() const override { return "orientation"; }
  int rowCount() const override { return S::angularDimension; }
  // Soft, its C is the twist it carries (like a spring's stretch), not an error.
  double positionError(std::span<const Body<D>> bodies) const override {
    return hertz_ > 0.0 ? 0.0 : Constraint<D>::positionError(bodies);
  }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    Row<D> blank;
    this->startRow(blank);
    blank.hertz = hertz_;
    blank.dampingRatio = dampingRatio_;
    writeOrientationRows(bodies, blank, rest_, rows);
  }

 private:
  typename S::Rotation rest_;
  double hertz_, dampingRatio_;
};

}  // namespace tether
