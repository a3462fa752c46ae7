#pragma once
// The compact copy of the rows and velocities that the Gauss-Seidel sweep runs on.
//
// A Row carries everything any solver, the trace and the panel may want (C, springs,
// motors, rates, ...); one sweep reads only a third of it. Copied once per substep into
// a HotRow (J, M^-1 J^T, b, gamma, effective mass, lambda, bounds, friction), laid out
// in the order of the sweep, and a BodyVelocity per body (linear and angular velocity
// only), the sweep streams through memory instead of striding over whole Rows and
// Bodies. The arithmetic is the same as on the Rows (the helpers of Row.h and
// RowUpdate.h take either), so the results are the same bits.
//
// lambda (and a friction row's bounds) and the velocities are written back within every
// iteration (lambda as the sweep makes it, the velocities after the sweep), so that
// whoever reads the Rows and Bodies between iterations (the trace, the solver panel)
// sees current values.

#include <span>
#include <vector>

#include "physics/constraints/Row.h"

namespace tether {

template <int D>
struct HotRow {
  using S = Space<D>;
  using Vec = typename S::Vec;
  using Angular = typename S::Angular;

  // J and M^-1 J^T (as in Row), the vectors first so that 2D packs without padding.
  Vec linearA, linearB, velocityPerImpulseA, velocityPerImpulseB;
  Angular angularA, angularB, angularVelocityPerImpulseA, angularVelocityPerImpulseB;
  double bias, softness, effectiveMass, lambda, lower, upper;
  double friction;
  int bodyA, bodyB;
  int frictionNormalOffset;  // to the normal row within the HotRows (0: not friction)
};

template <int D>
struct BodyVelocity {
  typename Space<D>::Vec linearVelocity;
  typename Space<D>::Angular angularVelocity;
};

// Where each row goes in the sweep: hot[positionOf[i]] is rows[i], hot[k] is
// rows[order[k]] (order empty: the rows' own order).
inline void placeRows(std::span<const int> order, size_t count, std::vector<int>& positionOf) {
  positionOf.resize(count);
  for (size_t k = 0; k < count; ++k) positionOf[order.empty() ? k : size_t(order[k])] = int(k);
}

// Row i's compact copy, placed at positionOf[i] (a friction row's offset to its normal
// row becomes the offset between their places).
template <int D>
void gatherHotRow(std::span<const Row<D>> rows, size_t i, std::span<const int> positionOf, std::span<HotRow<D>> hot) {
  const Row<D>& row = rows[i];
  const int k = positionOf[i];
  HotRow<D>& h = hot[size_t(k)];
  h.linearA = row.linearA;
  h.linearB = row.linearB;
  h.velocityPerImpulseA = row.velocityPerImpulseA;
  h.velocityPerImpulseB = row.velocityPerImpulseB;
  h.angularA = row.angularA;
  h.angularB = row.angularB;
  h.angularVelocityPerImpulseA = row.angularVelocityPerImpulseA;
  h.angularVelocityPerImpulseB = row.angularVelocityPerImpulseB;
  h.bias = row.bias;
  h.softness = row.softness;
  h.effectiveMass = row.effectiveMass;
  h.lambda = row.lambda;
  h.lower = row.lower;
  h.upper = row.upper;
  h.friction = row.friction;
  h.bodyA = row.bodyA;
  h.bodyB = row.bodyB;
  h.frictionNormalOffset =
      row.frictionNormalOffset == 0 ? 0 : positionOf[size_t(std::ptrdiff_t(i) + row.frictionNormalOffset)] - k;
}

// lambda, and the bounds a friction row set, back to the row's Row.
template <int D>
void writeBackHotRow(const HotRow<D>& hot, Row<D>& row) {
  row.lambda = hot.lambda;
  if (hot.frictionNormalOffset != 0) {
    row.lower = hot.lower;
    row.upper = hot.upper;
  }
}

template <int D>
void gatherVelocities(std::span<const Body<D>> bodies, std::vector<BodyVelocity<D>>& velocities) {
  velocities.resize(bodies.size());
  for (size_t j = 0; j < bodies.size(); ++j) velocities[j] = {bodies[j].linearVelocity, bodies[j].angularVelocity};
}

template <int D>
void writeBackVelocities(std::span<const BodyVelocity<D>> velocities, std::span<Body<D>> bodies) {
  for (size_t j = 0; j < bodies.size(); ++j) {
    bodies[j].linearVelocity = velocities[j].linearVelocity;
    bodies[j].angularVelocity = velocities[j].angularVelocity;
  }
}

}  // namespace tether
