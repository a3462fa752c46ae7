#include "physics/body/Shape.h"

#include <numbers>

namespace tether {

namespace {
constexpr double pi = std::numbers::pi;

double inverseOrZero(double inertia) { return inertia > 0.0 ? 1.0 / inertia : 0.0; }
}  // namespace

template <>
double shapeMeasure<2>(const Shape<2>& s) {
  switch (s.type) {
    case ShapeType::Box: return 4.0 * s.halfExtents.x() * s.halfExtents.y();
    case ShapeType::Sphere: return pi * s.radius * s.radius;
    case ShapeType::Capsule: return 4.0 * s.radius * s.halfLength + pi * s.radius * s.radius;
    case ShapeType::Point:
    case ShapeType::Plane:
    case ShapeType::Chain: return 0.0;
  }
  return 0.0;
}

template <>
double shapeMeasure<3>(const Shape<3>& s) {
  const double r = s.radius;
  switch (s.type) {
    case ShapeType::Box: return 8.0 * s.halfExtents.prod();
    case ShapeType::Sphere: return 4.0 / 3.0 * pi * r * r * r;
    case ShapeType::Capsule: return 2.0 * s.halfLength * pi * r * r + 4.0 / 3.0 * pi * r * r * r;
    case ShapeType::Point:
    case ShapeType::Plane:
    case ShapeType::Chain: return 0.0;
  }
  return 0.0;
}

// 2D moments of inertia about the centre (z axis):
//   box      m (w^2 + h^2) / 12 = m (hx^2 + hy^2) / 3
//   disc     m r^2 / 2
//   capsule  rectangle (2l x 2r) plus two half discs moved out by l; a half disc's
//            centroid lies 4r/(3 pi) from its flat edge, so by the parallel-axis theorem
//            I = m_rect ((2l)^2 + (2r)^2) / 12 + m_disc (r^2/2 + l^2 + 2 l 4r/(3 pi)).
template <>
double shapeInverseInertia<2>(const Shape<2>& s, double mass) {
  const double r = s.radius, l = s.halfLength;
  switch (s.type) {
    case ShapeType::Box:
      return inverseOrZero(mass * s.halfExtents.squaredNorm() / 3.0);
    case ShapeType::Sphere:
      return inverseOrZero(0.5 * mass * r * r);
    case ShapeType::Capsule: {
      const double rectArea = 4.0 * r * l, discArea = pi * r * r;
      const double rectMass = mass * rectArea / (rectArea + discArea);
      const double discMass = mass - rectMass;
      const double inertia = rectMass * (4.0 * l * l + 4.0 * r * r) / 12.0 +
                             discMass * (0.5 * r * r + l * l + 2.0 * l * 4.0 * r / (3.0 * pi));
      return inverseOrZero(inertia);
    }
    case ShapeType::Point:
    case ShapeType::Plane:
    case ShapeType::Chain: return 0.0;
  }
  return 0.0;
}

// 3D principal moments (body axes):
//   box      Ixx = m (hy^2 + hz^2) / 3, and cyclically
//   sphere   2 m r^2 / 5
//   capsule  along x: a cylinder (length 2l) plus two hemispheres moved out by l; a
//            hemisphere's centroid lies 3r/8 from its flat face, so
//            Ixx = m_cyl r^2/2 + 2 m_sph r^2/5,
//            Iyy = Izz = m_cyl (r^2/4 + (2l)^2/12) + m_sph (2r^2/5 + l^2 + 2 l 3r/8).
template <>
Eigen::Vector3d shapeInverseInertia<3>(const Shape<3>& s, double mass) {
  const double r = s.radius, l = s.halfLength;
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
  switch (s.type) {
    case ShapeType::Box: {
      const Eigen::Vector3d h2 = s.halfExtents.cwiseProduct(s.halfExtents);
      inertia = mass / 3.0 * Eigen::Vector3d(h2.y() + h2.z(), h2.x() + h2.z(), h2.x() + h2.y());
      break;
    }
    case ShapeType::Sphere:
      inertia.setConstant(0.4 * mass * r * r);
      break;
    case ShapeType::Capsule: {
      const double cylinderVolume = 2.0 * l * pi * r * r;
      const double sphereVolume = 4.0 / 3.0 * pi * r * r * r;
      const double cylinderMass = mass * cylinderVolume / (cylinderVolume + sphereVolume);
      const double sphereMass = mass - cylinderMass;
      const double axial = 0.5 * cylinderMass * r * r + 0.4 * sphereMass * r * r;
      const double transverse = cylinderMass * (0.25 * r * r + 4.0 * l * l / 12.0) +
                                sphereMass * (0.4 * r * r + l * l + 0.75 * l * r);
      inertia = Eigen::Vector3d(axial, transverse, transverse);
      break;
    }
    case ShapeType::Point:
    case ShapeType::Plane:
    case ShapeType::Chain: break;
  }
  return Eigen::Vector3d(inverseOrZero(inertia.x()), inverseOrZero(inertia.y()),
                         inverseOrZero(inertia.z()));
}

}  // namespace tether
