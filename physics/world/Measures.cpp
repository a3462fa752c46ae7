#include "physics/world/Measures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "physics/solvers/RowTargets.h"

namespace tether {

namespace {

// I w from the stored inverse inertia; a locked axis (inverse 0) carries no momentum.
double inertiaTimes(const Body<2>& body, double w) {
  return body.inverseInertiaLocal > 0.0 ? w / body.inverseInertiaLocal : 0.0;
}

Eigen::Vector3d inertiaTimes(const Body<3>& body, const Eigen::Vector3d& w) {
  const Eigen::Matrix3d R = body.rotation.toRotationMatrix();
  Eigen::Vector3d local = R.transpose() * w;
  for (int k = 0; k < 3; ++k) {
    const double inverse = body.inverseInertiaLocal[k];
    local[k] = inverse > 0.0 ? local[k] / inverse : 0.0;
  }
  return R * local;
}

}  // namespace

template <int D>
ConstraintErrorSummary constraintErrors(const World<D>& world) {
  ConstraintErrorSummary summary;
  double sumOfSquares = 0.0;
  size_t counted = 0;
  for (const auto& constraint : world.constraints()) {
    if (constraint->userInput()) continue;  // a grab's pull towards the cursor is no joint's error
    if (constraint->broken()) continue;     // holds nothing any more (BreakLimit.h)
    const double error = constraint->positionError(world.bodies());
    summary.max = std::max(summary.max, error);
    sumOfSquares += error * error;
    ++counted;
  }
  if (counted > 0) summary.rms = std::sqrt(sumOfSquares / double(counted));
  return summary;
}

template <int D>
double maxVelocityResidual(const World<D>& world) {
  double residual = 0.0;
  for (const Row<D>& row : world.rows()) residual = std::max(residual, rowResidual(row, world.bodies()));
  return residual;
}

template <int D>
double kineticEnergy(const World<D>& world) {
  using S = Space<D>;
  double energy = 0.0;
  for (const Body<D>& body : world.bodies()) {
    if (body.inverseMass > 0.0) {
      energy += 0.5 * body.linearVelocity.squaredNorm() / body.inverseMass;
    }
    energy += 0.5 * S::dot(body.angularVelocity, inertiaTimes(body, body.angularVelocity));
  }
  return energy;
}

template <int D>
double potentialEnergy(const World<D>& world) {
  double energy = 0.0;
  for (const Body<D>& body : world.bodies()) {
    if (body.inverseMass > 0.0) {
      energy -= world.settings().gravity.dot(body.position) / body.inverseMass;
    }
  }
  // Soft rows store energy: 1/2 k C^2, k as the row's spring (RowTargets.h springOf).
  std::array<Row<D>, Constraint<D>::maxRows> rows;
  for (const auto& constraint : world.constraints()) {
    const std::string_view type = constraint->typeName();
    if ((type != "spring" && type != "orientation") || constraint->broken()) continue;
    constraint->buildRows(world.bodies(), rows.data());
    for (int r = 0; r < constraint->rowCount(); ++r) {
      const Row<D>& row = rows[size_t(r)];
      energy += 0.5 * springOf(row).k * row.C * row.C;
    }
  }
  return energy;
}

template <int D>
typename Space<D>::Vec linearMomentum(const World<D>& world) {
  typename Space<D>::Vec momentum = Space<D>::zeroVec();
  for (const Body<D>& body : world.bodies()) {
    if (body.inverseMass > 0.0) momentum += body.linearVelocity / body.inverseMass;
  }
  return momentum;
}

template <int D>
typename Space<D>::Angular angularMomentum(const World<D>& world) {
  using S = Space<D>;
  typename S::Angular momentum = S::zeroAngular();
  for (const Body<D>& body : world.bodies()) {
    if (body.inverseMass > 0.0) {
      momentum += S::cross(body.position, body.linearVelocity / body.inverseMass);
    }
    momentum += inertiaTimes(body, body.angularVelocity);
  }
  return momentum;
}

template ConstraintErrorSummary constraintErrors<2>(const World<2>&);
template ConstraintErrorSummary constraintErrors<3>(const World<3>&);
template double maxVelocityResidual<2>(const World<2>&);
template double maxVelocityResidual<3>(const World<3>&);
template double kineticEnergy<2>(const World<2>&);
template double kineticEnergy<3>(const World<3>&);
template double potentialEnergy<2>(const World<2>&);
template double potentialEnergy<3>(const World<3>&);
template Space<2>::Vec linearMomentum<2>(const World<2>&);
template Space<3>::Vec linearMomentum<3>(const World<3>&);
template Space<2>::Angular angularMomentum<2>(const World<2>&);
template Space<3>::Angular angularMomentum<3>(const World<3>&);

}  // namespace tether
