#pragma once
// Narrow phase: where two shapes touch, or nearly touch. Only the pairs the demos need:
// sphere-sphere, sphere-box, sphere-plane, box-plane (a circle is a 2D sphere), and in
// 2D box against box and circle against a chain of segments (a traced terrain). Box
// against box in 3D, boxes against chains, and capsules are not collided.
//
// A contact point has a normal n from A to B and a point on each surface; its
// separation s = (pointB - pointA) . n is negative when the shapes overlap. Points
// with s up to the speculative margin are kept, so that a contact that will close in
// this step is already a constraint (Catto, "Speculative contacts", 2013).

#include <vector>

#include "physics/body/Body.h"

namespace tether {

template <int D>
struct ContactPoint {
  using Vec = typename Space<D>::Vec;
  int bodyA = 0;
  int bodyB = 0;
  Vec normal;      // unit, world, from A to B
  Vec pointA;      // on A's surface, world
  Vec pointB;      // on B's surface, world
  double separation = 0.0;
  int feature = 0;  // which point of the pair (a box vertex), for warm starting
};

// Appends the contact points of bodies a and b (indices ia, ib) with separation below
// margin; returns false when the pair of shapes is not one that collides.
template <int D>
bool collide(const Body<D>& a, int ia, const Body<D>& b, int ib, double margin, std::vector<ContactPoint<D>>& out);

}  // namespace tether
