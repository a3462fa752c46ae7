#pragma once
// The distance between an anchor point on each body: the geometry, C and J shared by
// every constraint that measures a length (the rigid rod, the rope, and later the spring).
//
//   pA = xA + RA anchorA,  pB = xB + RB anchorB,  d = pB - pA,  n = d / |d|
//   C  = |d| - L
//   J  = [-n, -(rA x n), n, (rB x n)]      since d|d|/dt = n . (vB + wB x rB - vA - wA x rA)

#include <span>

#include "physics/constraints/Constraint.h"

namespace tether {

template <int D>
struct AnchorSeparation {
  using Vec = typename Space<D>::Vec;

  Vec armA;       // RA anchorA: from A's centre to its anchor, world axes
  Vec armB;
  Vec direction;  // n, unit; +x when the anchors coincide (any unit vector is a valid J)
  double length;  // |d|

  static AnchorSeparation measure(const Body<D>& a, const Body<D>& b, const Vec& anchorA,
                                  const Vec& anchorB) {
    AnchorSeparation s;
    s.armA = a.arm(anchorA);
    s.armB = b.arm(anchorB);
    const Vec d = (b.position + s.armB) - (a.position + s.armA);
    s.length = d.norm();
    s.direction = s.length > 0.0 ? Vec(d / s.length) : Vec(Vec::UnitX());
    return s;
  }
};

// The base of the one-row constraints on an anchor distance; the types differ only in
// what C must satisfy (rod: C = 0, rope: C <= 0) and so in the bounds on lambda.
template <int D>
class AnchorDistanceConstraint : public Constraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  int rowCount() const override { return 1; }
  void evaluate(std::span<const Body<D>> bodies, double* C) const override {
    C[0] = separation(bodies).length - length_;
  }

  // L: the rod's length, the rope's maximum length.
  double length() const { return length_; }

 protected:
  AnchorDistanceConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB,
                           double length)
      : Constraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB)),
        length_(length) {}

  AnchorSeparation<D> separation(std::span<const Body<D>> bodies) const {
    return AnchorSeparation<D>::measure(bodies[this->bodyA()], bodies[this->bodyB()], this->anchorA(),
                                        this->anchorB());
  }

  // The row with C = |d| - L and J = [-n, -(rA x n), n, (rB x n)]; kind and bounds are
  // the caller's.
  void buildDistanceRow(std::span<const Body<D>> bodies, Row<D>& row) const {
    this->startRow(row);
    const AnchorSeparation<D> s = separation(bodies);
    row.C = s.length - length_;
    setPointJacobian(row, bodies, s.armA, s.armB, s.direction);
    row.curvature = s.length > 0.0 ? 1.0 / s.length : 0.0;  // n turns as d does
  }

  void setLength(double length) { length_ = length; }

 private:
  double length_;
};

}  // namespace tether
