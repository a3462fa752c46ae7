#pragma once
// Breakable constraints: a constraint breaks in the step whose force (or torque) passes
// its limit, and has no rows from the next step on.
//
// The load a constraint carried over a step comes from what its rows applied:
//   F_row = (sum over the step's substeps of lambda_row) / dt
// (every solver keeps lambda as an impulse, N s or N m s; Solver::rowForce is where a
// solver whose lambda means something else converts it). A row whose Jacobian has no
// linear part (J = [0, angularA, 0, angularB]) is a torque row (a weld's or a hinge
// limit's angle); every other row is a force row (a rod, a point joint's axes). The
// point rows of a joint are orthogonal directions, so the force the joint carries is
// the Euclidean norm over its force rows, and likewise the torque:
//   |F| = sqrt(sum over force rows of F_row^2),  |tau| = sqrt(sum over torque rows of tau_row^2)
// The constraint breaks when |F| > break_force or |tau| > break_torque: strictly above,
// so a load exactly at the limit holds (the test's "never below it").

#include <cmath>
#include <limits>

#include "physics/constraints/Row.h"

namespace tether {

// Infinite: never breaks (the default).
struct BreakLimit {
  double force = std::numeric_limits<double>::infinity();   // N
  double torque = std::numeric_limits<double>::infinity();  // N m
  bool breakable() const { return std::isfinite(force) || std::isfinite(torque); }
};

// The force and torque a constraint carried over the last step.
struct JointLoad {
  double force = 0.0;   // N
  double torque = 0.0;  // N m
};

// A row of angular parts only: it carries a torque.
template <int D>
bool isTorqueRow(const Row<D>& row) {
  return row.linearA.squaredNorm() == 0.0 && row.linearB.squaredNorm() == 0.0;
}

// The load from a constraint's rows (their Jacobians) and each row's force over the step.
template <int D>
JointLoad jointLoad(const Row<D>* rows, const double* rowForces, int count) {
  double forceSquared = 0.0, torqueSquared = 0.0;
  for (int j = 0; j < count; ++j) {
    (isTorqueRow(rows[j]) ? torqueSquared : forceSquared) += rowForces[j] * rowForces[j];
  }
  return {std::sqrt(forceSquared), std::sqrt(torqueSquared)};
}

inline bool breaksUnder(const BreakLimit& limit, const JointLoad& load) {
  return load.force > limit.force || load.torque > limit.torque;
}

}  // namespace tether
