#pragma once
// Ray casts against the shapes contacts know (box, sphere, plane, chain): where a ray
// from an origin along a unit direction first meets a body, within a maximum distance.
// The ninja rope's hook is one.
//
//   box     slab test in the box's frame: the ray enters each slab |x_k| <= h_k between
//           t = (-h_k - o_k) / d_k and (h_k - o_k) / d_k; the hit is the latest entry,
//           if it comes before the earliest exit (Kay and Kajiya 1986)
//   sphere  |o + t d - c| = r, the smaller root
//   plane   (o + t d - p) . n = 0 from above

#include <optional>
#include <span>

#include "physics/body/Body.h"

namespace tether {

template <int D>
struct RayHit {
  using Vec = typename Space<D>::Vec;
  int body = -1;
  double distance = 0.0;
  Vec point;   // world
  Vec normal;  // of the surface hit, world, unit
};

// The first hit on a body that collides, is not `ignore`, and (when staticOnly) is static.
template <int D>
std::optional<RayHit<D>> rayCast(std::span<const Body<D>> bodies, const typename Space<D>::Vec& origin,
                                 const typename Space<D>::Vec& direction, double maxDistance, int ignore = -1,
                                 bool staticOnly = false);

}  // namespace tether
