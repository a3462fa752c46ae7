#pragma once
// The gyroscopic term of a tumbling 3D body: without torque, angular momentum
// L = I w is conserved, but w is not when I is not a multiple of the identity. Euler's
// equations in the body frame, I dw/dt + w x (I w) = 0, are integrated implicitly with
// one Newton step (Catto, "Numerical Methods", GDC 2015; as in Bullet's
// computeGyroscopicImpulseImplicit_Body):
//
//   f(w2)  = I (w2 - w1) + h w2 x (I w2) = 0
//   w2     = w1 - J^-1 f(w1),   J = I + h (skew(w1) I - skew(I w1))
//
// In 2D the term vanishes (w is always along z).

#include "physics/body/Body.h"

namespace tether {

inline void applyGyroscopicTerm(Body<2>&, double) {}

inline void applyGyroscopicTerm(Body<3>& body, double h) {
  const Eigen::Vector3d& inverseInertia = body.inverseInertiaLocal;
  if ((inverseInertia.array() <= 0.0).any()) return;  // a locked axis: leave w alone
  const Eigen::Matrix3d inertia = inverseInertia.cwiseInverse().asDiagonal();
  const Eigen::Matrix3d R = body.rotation.toRotationMatrix();
  const Eigen::Vector3d w = R.transpose() * body.angularVelocity;  // body frame
  const Eigen::Vector3d L = inertia * w;
  auto skew = [](const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
  };
  const Eigen::Vector3d f = h * w.cross(L);
  const Eigen::Matrix3d J = inertia + h * (skew(w) * inertia - skew(L));
  const Eigen::Vector3d wNext = w - J.partialPivLu().solve(f);
  body.angularVelocity = R * wNext;
}

}  // namespace tether
