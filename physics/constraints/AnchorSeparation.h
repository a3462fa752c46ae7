#pragma once
// The separation of two anchor points, one on each body: the geometry shared by every
// constraint that measures a distance (the rigid rod, the rope, the spring).
//
//   pA = xA + RA anchorA,  pB = xB + RB anchorB,  d = pB - pA,  n = d / |d|

#include <span>

#include "physics/constraints/Row.h"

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

  // d|d|/dt = n . (vB + wB x rB - vA - wA x rA):  J = [-n, -(rA x n), n, (rB x n)].
  void writeJacobian(Row<D>& row, std::span<const Body<D>> bodies) const {
    setPointJacobian(row, bodies, armA, armB, direction);
  }
};

}  // namespace tether
