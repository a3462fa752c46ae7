#pragma once
// Quantities computed from a world's state, for metrics, the state file and tests.

#include "physics/world/World.h"

namespace tether {

struct ConstraintErrorSummary {
  double max = 0.0;  // max over constraints of the constraint's error (see positionError)
  double rms = 0.0;  // root mean square over constraints
};
// Over the world's own constraints: the user's input (a mouse grab) pulls towards a
// cursor and is no joint, so its distance from it is not counted.

template <int D>
ConstraintErrorSummary constraintErrors(const World<D>& world);

// max over the current rows of the velocity residual |J v + b| (see rowResidual).
template <int D>
double maxVelocityResidual(const World<D>& world);

// Sum over bodies of 1/2 m |v|^2 + 1/2 w . I w (joules).
template <int D>
double kineticEnergy(const World<D>& world);

// Sum over moving bodies of -m g . x (joules; zero at the origin), plus the energy the
// soft rows of springs and soft orientation constraints store, 1/2 k C^2.
template <int D>
double potentialEnergy(const World<D>& world);

// Sum of m v over moving bodies.
template <int D>
typename Space<D>::Vec linearMomentum(const World<D>& world);

// Sum of x x (m v) + I w about the origin (a scalar about z in 2D).
template <int D>
typename Space<D>::Angular angularMomentum(const World<D>& world);

}  // namespace tether
