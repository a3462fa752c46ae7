#pragma once
// Shapes a body can have, and the mass properties that follow from them.
//
// A shape is described in the body frame, centred on the centre of mass:
//   box      half_extents (hx, hy[, hz])
//   sphere   radius (a circle in 2D)
//   capsule  radius r around the segment from (-l, 0[, 0]) to (l, 0[, 0]), l = half_length
//   point    nothing: a particle with mass but no extent and no rotation
//   plane    the half space below the plane through the body's centre with the
//            (body-frame) normal: static ground for contacts, no mass
//   chain    2D only: closed loops of segments in the body frame, the outline of static
//            ground such as a traced terrain (collision/SegmentChain.h); no mass

#include <memory>

#include "physics/math/Space.h"

namespace tether {

enum class ShapeType { Box, Sphere, Capsule, Point, Plane, Chain };

struct SegmentChain;

template <int D>
struct Shape {
  using Vec = typename Space<D>::Vec;

  ShapeType type = ShapeType::Point;
  Vec halfExtents = Vec::Zero();  // Box
  double radius = 0.0;            // Sphere, Capsule
  double halfLength = 0.0;        // Capsule
  Vec normal = Vec::UnitY();      // Plane, body frame, unit
  // Chain: shared, never changed once made (a terrain that changes makes a new one).
  std::shared_ptr<const SegmentChain> chain = nullptr;

  static Shape box(const Vec& halfExtents) { return {ShapeType::Box, halfExtents, 0.0, 0.0}; }
  static Shape sphere(double radius) { return {ShapeType::Sphere, Vec::Zero(), radius, 0.0}; }
  static Shape capsule(double radius, double halfLength) {
    return {ShapeType::Capsule, Vec::Zero(), radius, halfLength};
  }
  static Shape point() { return {}; }
  static Shape plane(const Vec& normal) { return {ShapeType::Plane, Vec::Zero(), 0.0, 0.0, normal.normalized()}; }
  static Shape segmentChain(std::shared_ptr<const SegmentChain> segments) {
    return {ShapeType::Chain, Vec::Zero(), 0.0, 0.0, Vec::UnitY(), std::move(segments)};
  }
};

// Area in 2D, volume in 3D (m^2 or m^3): mass = density * measure.
template <int D>
double shapeMeasure(const Shape<D>& shape);

// Body-frame inverse inertia of a shape of the given mass about its centre of mass.
// A point has none: its angular degrees of freedom are not modelled (inverse inertia 0).
template <int D>
typename Space<D>::LocalInverseInertia shapeInverseInertia(const Shape<D>& shape, double mass);

}  // namespace tether
