#pragma once
// Hinge (revolute joint, the tutorial's door): one rotational degree of freedom about
// an axis through a pivot, with optional angle limits and a motor.
//
//   point rows   the ball-and-socket rows: C = pB - pA = 0                (D rows)
//   axis rows    3D only: B's hinge axis stays on A's. With a = RA axisA and u1, u2
//                perpendicular to B's axis, C_k = a . u_k = 0 and
//                J_k = [0, -(u_k x a), 0, (u_k x a)]                     (2 rows)
//   limits       theta - lower >= 0, theta - upper <= 0 about the axis, where theta is
//                B's turn relative to A since the hinge was made; J = [0, -a, 0, a]
//   motor        J v = a . (wB - wA) -> speed, |lambda| <= max torque * h
//
// In 2D the axis is z and there are no axis rows (a 2D ball-and-socket is already a hinge).

#include "physics/constraints/Constraint.h"
#include "physics/constraints/JointRows.h"

namespace tether {

template <int D>
class HingeConstraint final : public Constraint<D> {
 public:
  using S = Space<D>;
  using Vec = typename S::Vec;

  // axisA: the hinge axis in A's frame (3D; ignored in 2D). The rest rotation is the
  // bodies' relative rotation now (theta = 0).
  HingeConstraint(std::string name, std::span<const Body<D>> bodies, int bodyA, int bodyB, Vec anchorA, Vec anchorB,
                  const Vec& axisA, AxisDrive<D> drive);

  const char* typeName() const override { return "hinge"; }
  int rowCount() const override { return D + (D == 3 ? 2 : 0) + drive_.rowCount(); }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override;
  double positionError(std::span<const Body<D>> bodies) const override { return this->errorOfRows(bodies); }

  // theta: B's turn about the axis relative to A since the hinge was made, radians.
  double angle(std::span<const Body<D>> bodies) const;
  // The angle between A's and B's hinge axes (3D; 0 in 2D): what the axis rows prevent.
  double axisError(std::span<const Body<D>> bodies) const;
  // A.axis . (wB - wA): how fast the hinge turns.
  double angularSpeed(std::span<const Body<D>> bodies) const;

  AxisDrive<D>& drive() { return drive_; }
  const AxisDrive<D>& drive() const { return drive_; }

 private:
  typename S::Angular worldAxis(const Body<D>& a) const;

  typename S::Rotation rest_;
  Vec axisA_, axisB_;      // the hinge axis in each body's frame (3D)
  Vec normalB1_, normalB2_;  // perpendicular to it in B's frame (3D)
  AxisDrive<D> drive_;
};

}  // namespace tether
