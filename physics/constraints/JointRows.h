#pragma once
// Rows shared by the joints (hinge, weld, orientation, prismatic): one home for the
// angular Jacobian, the relative rotation and the limit-and-motor rows of a joint axis.

#include <cmath>
#include <span>

#include "physics/constraints/Row.h"

namespace tether {

// An angular row about the world axis u (unit):
//   C' = u . (wB - wA),   J = [0, -u, 0, u],   K = u . (IA^-1 + IB^-1) u
template <int D>
void setAngularJacobian(Row<D>& row, std::span<const Body<D>> bodies, const typename Space<D>::Angular& u) {
  using S = Space<D>;
  row.angularA = -u;
  row.angularB = u;
  const Body<D>& a = bodies[row.bodyA];
  const Body<D>& b = bodies[row.bodyB];
  row.angularVelocityPerImpulseA = S::apply(a.inverseInertiaWorld, row.angularA);
  row.angularVelocityPerImpulseB = S::apply(b.inverseInertiaWorld, row.angularB);
  const double K = S::dot(row.angularA, row.angularVelocityPerImpulseA) + S::dot(row.angularB, row.angularVelocityPerImpulseB);
  row.effectiveMass = K > 0.0 ? 1.0 / K : 0.0;
}

// How far B has turned relative to A since the joint was made, in A's frame:
//   2D: the angle thetaB - thetaA - theta0
//   3D: the quaternion q with qB = qA q q0, where q0 = qA0^-1 qB0 (the rest rotation)
inline double relativeRotation(double rotationA, double rotationB, double rest) { return rotationB - rotationA - rest; }
inline Eigen::Quaterniond relativeRotation(const Eigen::Quaterniond& qA, const Eigen::Quaterniond& qB,
                                           const Eigen::Quaterniond& rest) {
  Eigen::Quaterniond q = qA.conjugate() * qB * rest.conjugate();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the short way round
  return q;
}
inline double restRotation(double rotationA, double rotationB) { return rotationB - rotationA; }
inline Eigen::Quaterniond restRotation(const Eigen::Quaterniond& qA, const Eigen::Quaterniond& qB) {
  return qA.conjugate() * qB;
}

// The angle of a relative rotation about a unit axis of A's frame (3D), or the angle
// itself (2D): theta = 2 atan2(q.vec . axis, q.w).
inline double angleAbout(const Eigen::Quaterniond& q, const Eigen::Vector3d& axis) {
  return 2.0 * std::atan2(q.vec().dot(axis), q.w());
}

// The D rows that hold an anchor on each body at the same world point (the
// ball-and-socket rows, also the positional part of hinge, weld):
//   C_k = e_k . (pB - pA),   J_k = [-e_k, -(rA x e_k), e_k, (rB x e_k)]
// blank carries the bodies (Constraint::startRow).
template <int D>
void writePointRows(std::span<const Body<D>> bodies, const Row<D>& blank, const typename Space<D>::Vec& anchorA,
                    const typename Space<D>::Vec& anchorB, Row<D>* rows) {
  using Vec = typename Space<D>::Vec;
  const Body<D>& a = bodies[blank.bodyA];
  const Body<D>& b = bodies[blank.bodyB];
  const Vec armA = a.arm(anchorA);
  const Vec armB = b.arm(anchorB);
  const Vec separation = (b.position + armB) - (a.position + armA);
  for (int k = 0; k < D; ++k) {
    rows[k] = blank;
    rows[k].C = separation[k];
    setPointJacobian(rows[k], bodies, armA, armB, Vec(Vec::Unit(k)));
  }
}

// The rows that hold B's orientation relative to A at its rest rotation (a weld's
// angular part, the orientation constraint), one per world axis:
//   2D  C = thetaB - thetaA - theta0,  J = [0, -1, 0, 1]
//   3D  C = R_A (2 vec(q)) with q = relativeRotation (the rotation vector for small q),
//       J_k = [0, -e_k, 0, e_k]  (exact as C -> 0: d/dt 2 vec(q) = wB - wA there)
template <int D>
void writeOrientationRows(std::span<const Body<D>> bodies, const Row<D>& blank,
                          const typename Space<D>::Rotation& rest, Row<D>* rows) {
  const Body<D>& a = bodies[blank.bodyA];
  const Body<D>& b = bodies[blank.bodyB];
  if constexpr (D == 2) {
    rows[0] = blank;
    rows[0].C = relativeRotation(a.rotation, b.rotation, rest);
    setAngularJacobian(rows[0], bodies, 1.0);
  } else {
    const Eigen::Vector3d error = a.arm(Eigen::Vector3d(2.0 * relativeRotation(a.rotation, b.rotation, rest).vec()));
    for (int k = 0; k < 3; ++k) {
      rows[k] = blank;
      rows[k].C = error[k];
      setAngularJacobian(rows[k], bodies, Eigen::Vector3d(Eigen::Vector3d::Unit(k)));
    }
  }
}

// A joint axis's optional limits and motor. Given a row whose J measures the axis's
// speed (angular for a hinge, along the slide for a prismatic joint) and the position
// along the axis (angle or distance), writes
//   lower limit  C = x - lower >= 0   (lambda >= 0, speculative while inside)
//   upper limit  C = x - upper <= 0   (lambda <= 0)
//   motor        J v -> speed, |lambda| <= max force (or torque) * h
template <int D>
struct AxisDrive {
  bool limited = false;
  double lower = 0.0, upper = 0.0;  // radians or metres
  bool motor = false;
  double speed = 0.0;               // rad/s or m/s
  double maxForce = 0.0;            // N m or N

  int rowCount() const { return (limited ? 2 : 0) + (motor ? 1 : 0); }

  void writeRows(const Row<D>& axisRow, double position, Row<D>* rows) const {
    int k = 0;
    if (limited) {
      rows[k] = axisRow;
      rows[k].kind = RowKind::AtLeastZero;
      rows[k].C = position - lower;
      rows[k].lower = 0.0;
      ++k;
      rows[k] = axisRow;
      rows[k].kind = RowKind::AtMostZero;
      rows[k].C = position - upper;
      rows[k].upper = 0.0;
      ++k;
    }
    if (motor) {
      rows[k] = axisRow;
      rows[k].kind = RowKind::Motor;
      rows[k].C = 0.0;
      rows[k].targetSpeed = speed;
      rows[k].lower = -maxForce;  // a force: RowTargets.h makes it an impulse (times h)
      rows[k].upper = maxForce;
      rows[k].boundsAreForces = true;
    }
  }
};

}  // namespace tether
