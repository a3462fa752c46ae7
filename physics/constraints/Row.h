#pragma once
// Row<D>: one scalar constraint equation, the whole contract between constraints and
// solvers. A constraint writes rows; a solver reads and updates them.
//
//   C            position error of the row (metres or radians)
//   J            Jacobian blocks [linearA, angularA, linearB, angularB], so that
//                dC/dt = J v = linearA.vA + angularA.wA + linearB.vB + angularB.wB
//   K            J M^-1 J^T, the row's "constraint mass" seen from lambda
//   effectiveMass 1 / K (0 when no body can move along the row)
//   bias         b, the velocity target term: the solver drives J v + b to 0
//   lambda       accumulated impulse of the row in this (sub)step, clamped to
//                [lower, upper]; the impulse it applies is J^T lambda
//
// The M^-1 J^T blocks are kept beside J so that applying an impulse is a few
// multiply-adds, with no inertia look-ups in the solver's inner loop.

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "physics/body/Body.h"

namespace tether {

// What C must satisfy: an equality (rods, joints), C <= 0 (a rope is never longer than
// its length: its lambda only pulls, lambda <= 0), or C >= 0 (a contact never
// penetrates: its lambda only pushes, lambda >= 0).
// A motor row has no C: it drives J v to a target speed with a bounded impulse.
enum class RowKind { Equality, AtMostZero, AtLeastZero, Motor };

template <int D>
struct Row {
  using S = Space<D>;
  using Vec = typename S::Vec;
  using Angular = typename S::Angular;

  int bodyA = 0;
  int bodyB = 0;

  // J
  Vec linearA = S::zeroVec();
  Angular angularA = S::zeroAngular();
  Vec linearB = S::zeroVec();
  Angular angularB = S::zeroAngular();

  // M^-1 J^T, block by block: the velocity change per unit of lambda.
  Vec velocityPerImpulseA = S::zeroVec();
  Angular angularVelocityPerImpulseA = S::zeroAngular();
  Vec velocityPerImpulseB = S::zeroVec();
  Angular angularVelocityPerImpulseB = S::zeroAngular();

  RowKind kind = RowKind::Equality;
  double C = 0.0;
  double bias = 0.0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double effectiveMass = 0.0;
  double lambda = 0.0;

  // Rows that carry their own velocity target (set per substep by RowTargets.h, after
  // the solver's own bias, so that they mean the same under every solver):
  double softness = 0.0;      // gamma in J v + b + gamma lambda = 0 (springs; 0: rigid)
  double hertz = 0.0;         // a spring row's stiffness and damping, turned into
  double dampingRatio = 0.0;  //   softness and bias for the substep
  double stiffness = 0.0;     // or given directly: k (N/m) and c (N s/m)
  double damping = 0.0;
  double targetSpeed = 0.0;   // Motor rows: J v driven to this speed
  double bounce = 0.0;        // contact normals: separating speed wanted (restitution)
  double rate = 0.0;          // a moving target, dC/dt = J v - rate (a rope reeling at dL/dt)
  bool keepsBias = false;     // the bias is a target, not a position correction
  // lower and upper came as a force or torque (N, N m: a motor's, a grab's maximum
  // force), not as an impulse: RowTargets.h makes them the impulse of one substep.
  bool boundsAreForces = false;
  // Friction rows: |lambda| <= friction * lambda of the contact's normal row, which is
  // frictionNormalOffset rows before this one (0: not a friction row).
  int frictionNormalOffset = 0;
  double friction = 0.0;

  // For position-level solvers (AVBD), the curvature of C, which J alone does not give
  // (GeometricStiffness.h): a row that acts at a point along a direction n = linearB has
  // the point's world arm on each body (0 for an angular row), and curvature 1 / |d| when
  // n turns with the anchors' separation d (a distance row; 0 when n is fixed).
  Vec armA = S::zeroVec();
  Vec armB = S::zeroVec();
  double curvature = 0.0;
};

// The quantity every iterative solver drives to zero, J v + b + gamma lambda; the row's
// solve is delta lambda = -effectiveMass * rowVelocityError(row, jv).
// (These helpers take any row with Row's member names: a Row, or the Gauss-Seidel
// sweep's compact copy of one, HotRow.h; and any body with Body's velocity names.)
template <class RowType>
double rowVelocityError(const RowType& row, double jv) {
  return jv + row.bias + row.softness * row.lambda;
}

// A limit row away from its limit (a slack rope, C < 0; a contact with a gap, C > 0):
// its bias is the speculative C / h, which lets the bodies close the gap and no more.
template <class RowType>
bool isSlack(const RowType& row) {
  return (row.kind == RowKind::AtMostZero && row.C < 0.0) || (row.kind == RowKind::AtLeastZero && row.C > 0.0);
}

// What a relax pass (soft step's, after the positions move) drives to zero: the rigid row
// without its position correction, J v - rate (a moving target still moves). Rows whose
// bias is a target keep J v + b + gamma lambda: a slack limit may not pull its bodies past
// slack, a motor keeps its speed, a spring its force, a bouncing contact its bounce.
template <class RowType>
double relaxVelocityError(const RowType& row, double jv) {
  return isSlack(row) || row.keepsBias ? rowVelocityError(row, jv) : jv - row.rate;
}

// Rows whose velocity target is their own (RowTargets.h), not a position correction:
// motors and springs. Solvers neither soften them nor project them.
template <int D>
bool setsItsOwnTarget(const Row<D>& row) {
  return row.kind == RowKind::Motor || row.hertz > 0.0 || row.stiffness > 0.0;
}

// A friction row's bounds follow its contact's normal impulse (Coulomb's cone, one
// direction at a time): -mu lambda_n <= lambda_t <= mu lambda_n.
template <class RowType>
void limitFriction(std::span<RowType> rows, size_t i) {
  RowType& row = rows[i];
  if (row.frictionNormalOffset == 0) return;
  const double limit = row.friction * rows[size_t(std::ptrdiff_t(i) + row.frictionNormalOffset)].lambda;
  row.lower = -limit;
  row.upper = limit;
}

// One body's share of K_ij = J_i M^-1 J_j^T: row i's Jacobian block on the body (its A or
// its B side) times row j's M^-1 J^T block on the same body. K_ij sums this over the
// moving bodies the two rows share (ConstraintMatrix.h; a joint's block, RowBlocks.h).
template <int D>
double rowCoupling(const Row<D>& i, bool iOnA, const Row<D>& j, bool jOnA) {
  using S = Space<D>;
  const auto& linear = iOnA ? i.linearA : i.linearB;
  const auto& angular = iOnA ? i.angularA : i.angularB;
  const auto& velocity = jOnA ? j.velocityPerImpulseA : j.velocityPerImpulseB;
  const auto& angularVelocity = jOnA ? j.angularVelocityPerImpulseA : j.angularVelocityPerImpulseB;
  return linear.dot(velocity) + S::dot(angular, angularVelocity);
}

// J v for the velocities of the row's two bodies a and b.
template <class RowType, class Velocities>
double jacobianTimesVelocity(const RowType& row, const Velocities& a, const Velocities& b) {
  using S = typename RowType::S;
  return row.linearA.dot(a.linearVelocity) + S::dot(row.angularA, a.angularVelocity) +
         row.linearB.dot(b.linearVelocity) + S::dot(row.angularB, b.angularVelocity);
}

// J v for the bodies' current velocities.
template <int D>
double jacobianTimesVelocity(const Row<D>& row, std::span<const Body<D>> bodies) {
  return jacobianTimesVelocity(row, bodies[row.bodyA], bodies[row.bodyB]);
}

// The velocity residual of a row, |J v + b|, with the bounds taken into account: a row
// held at a bound by the clamp (a slack rope, a separating contact) has no residual when
// the solver would push it further past that bound.
// relax: the residual of the relax pass's equation (relaxVelocityError) instead.
template <int D>
double rowResidual(const Row<D>& row, std::span<const Body<D>> bodies, bool relax = false) {
  const double jv = jacobianTimesVelocity(row, bodies);
  const double r = relax ? relaxVelocityError(row, jv) : rowVelocityError(row, jv);
  // The solver's next delta lambda is -effectiveMass r.
  if (row.lambda >= row.upper && r < 0.0) return 0.0;
  if (row.lambda <= row.lower && r > 0.0) return 0.0;
  return std::abs(r);
}

// v += M^-1 J^T deltaLambda, for the velocities of the row's two bodies a and b.
template <class RowType, class Velocities>
void applyImpulse(const RowType& row, double deltaLambda, Velocities& a, Velocities& b) {
  a.linearVelocity += row.velocityPerImpulseA * deltaLambda;
  a.angularVelocity += row.angularVelocityPerImpulseA * deltaLambda;
  b.linearVelocity += row.velocityPerImpulseB * deltaLambda;
  b.angularVelocity += row.angularVelocityPerImpulseB * deltaLambda;
}

// v += M^-1 J^T deltaLambda, for both bodies of the row.
template <int D>
void applyImpulse(const Row<D>& row, double deltaLambda, std::span<Body<D>> bodies) {
  applyImpulse(row, deltaLambda, bodies[row.bodyA], bodies[row.bodyB]);
}

// Writes J for a point-to-point row along the unit world direction n between the anchor
// of A (at arm rA from A's centre) and the anchor of B (arm rB):
//   C grows as the anchors separate along n, so
//   J = [-n, -(rA x n), n, (rB x n)]
// then M^-1 J^T and the effective mass
//   K = mA^-1 + (rA x n) . IA^-1 (rA x n) + mB^-1 + (rB x n) . IB^-1 (rB x n).
template <int D>
void setPointJacobian(Row<D>& row, std::span<const Body<D>> bodies, const typename Space<D>::Vec& rA,
                      const typename Space<D>::Vec& rB, const typename Space<D>::Vec& n) {
  using S = Space<D>;
  row.linearA = -n;
  row.armA = rA;
  row.armB = rB;
  row.angularA = -S::cross(rA, n);
  row.linearB = n;
  row.angularB = S::cross(rB, n);
  const Body<D>& a = bodies[row.bodyA];
  const Body<D>& b = bodies[row.bodyB];
  row.velocityPerImpulseA = a.inverseMass * row.linearA;
  row.angularVelocityPerImpulseA = S::apply(a.inverseInertiaWorld, row.angularA);
  row.velocityPerImpulseB = b.inverseMass * row.linearB;
  row.angularVelocityPerImpulseB = S::apply(b.inverseInertiaWorld, row.angularB);
  const double K = row.linearA.dot(row.velocityPerImpulseA) +
                   S::dot(row.angularA, row.angularVelocityPerImpulseA) +
                   row.linearB.dot(row.velocityPerImpulseB) +
                   S::dot(row.angularB, row.angularVelocityPerImpulseB);
  row.effectiveMass = K > 0.0 ? 1.0 / K : 0.0;
}

}  // namespace tether
