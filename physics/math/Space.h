#pragma once
// Space<D>: the types and the few operations that differ between 2D and 3D.
//
// Everything else in physics/ is written once against these names, so a Jacobian row
// reads the same in both spaces:  J = [-n, -(rA x n), n, (rB x n)].
//
//              Space<2>                     Space<3>
//   Vec        Eigen::Vector2d              Eigen::Vector3d
//   Angular    double (rotation about z)    Eigen::Vector3d
//   Rotation   double (angle, radians)      Eigen::Quaterniond (unit)
//   inertia    scalar                       3x3 matrix (world), diagonal (body frame)

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace tether {

template <int D>
struct Space;

template <>
struct Space<2> {
  static constexpr int dimension = 2;
  static constexpr int angularDimension = 1;

  using Vec = Eigen::Vector2d;
  using Angular = double;
  using Rotation = double;
  using LocalInverseInertia = double;  // about the centre of mass
  using WorldInverseInertia = double;  // the same in 2D: rotation does not change it

  static Vec zeroVec() { return Vec::Zero(); }
  static Angular zeroAngular() { return 0.0; }
  static Rotation identity() { return 0.0; }

  // r x n: the z component of the 3D cross product of two in-plane vectors.
  static Angular cross(const Vec& r, const Vec& n) { return r.x() * n.y() - r.y() * n.x(); }
  // w x r for an angular velocity w about z: the velocity of a point at r.
  static Vec cross(Angular w, const Vec& r) { return Vec(-w * r.y(), w * r.x()); }

  static double dot(Angular a, Angular b) { return a * b; }

  static Vec rotate(Rotation angle, const Vec& v) {
    const double c = std::cos(angle), s = std::sin(angle);
    return Vec(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  }
  static Vec inverseRotate(Rotation angle, const Vec& v) { return rotate(-angle, v); }

  // Rotation after turning with constant angular velocity w for time h.
  static Rotation integrate(Rotation angle, Angular w, double h) { return angle + w * h; }

  static WorldInverseInertia worldInverseInertia(Rotation, LocalInverseInertia local) {
    return local;
  }
  static Angular apply(WorldInverseInertia inverseInertia, Angular torque) {
    return inverseInertia * torque;
  }
  static bool isZero(LocalInverseInertia inverseInertia) { return inverseInertia == 0.0; }
  static bool allFinite(Angular a) { return std::isfinite(a); }
  static bool allFinite(const Vec& v) { return v.allFinite(); }
};

template <>
struct Space<3> {
  static constexpr int dimension = 3;
  static constexpr int angularDimension = 3;

  using Vec = Eigen::Vector3d;
  using Angular = Eigen::Vector3d;
  using Rotation = Eigen::Quaterniond;
  using LocalInverseInertia = Eigen::Vector3d;  // diagonal, principal axes = body axes
  using WorldInverseInertia = Eigen::Matrix3d;  // R diag(I^-1) R^T

  static Vec zeroVec() { return Vec::Zero(); }
  static Angular zeroAngular() { return Angular::Zero(); }
  static Rotation identity() { return Rotation::Identity(); }

  static Angular cross(const Vec& r, const Vec& n) { return r.cross(n); }

  static double dot(const Angular& a, const Angular& b) { return a.dot(b); }

  static Vec rotate(const Rotation& q, const Vec& v) { return q * v; }
  static Vec inverseRotate(const Rotation& q, const Vec& v) { return q.conjugate() * v; }

  // Rotation after turning with constant (world) angular velocity w for time h:
  // q' = exp(h w / 2) q, the exact rotation by |w| h about w / |w|, then renormalised
  // so that round-off cannot make q drift off the unit sphere. The exact map (rather than
  // q += h/2 (0, w) q) makes a planar 3D scene turn exactly as its 2D twin.
  static Rotation integrate(const Rotation& q, const Angular& w, double h) {
    const double angle = w.norm() * h;
    if (angle == 0.0) return q;
    Rotation turned = Rotation(Eigen::AngleAxisd(angle, w.normalized())) * q;
    turned.normalize();
    return turned;
  }

  static WorldInverseInertia worldInverseInertia(const Rotation& q,
                                                 const LocalInverseInertia& local) {
    const Eigen::Matrix3d R = q.toRotationMatrix();
    return R * local.asDiagonal() * R.transpose();
  }
  static Angular apply(const WorldInverseInertia& inverseInertia, const Angular& torque) {
    return inverseInertia * torque;
  }
  static bool isZero(const LocalInverseInertia& inverseInertia) {
    return inverseInertia.isZero(0.0);
  }
  static bool allFinite(const Vec& v) { return v.allFinite(); }
};

}  // namespace tether
