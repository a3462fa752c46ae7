#include "physics/solvers/AvbdSolver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "physics/solvers/RowReport.h"
#include "physics/solvers/RowTargets.h"

namespace tether {

namespace {

// Rows measured by the substep's motion along J instead of a C(x): motors and friction.
template <int D>
bool isVelocityRow(const Row<D>& row) {
  return row.kind == RowKind::Motor || row.frictionNormalOffset != 0;
}

// Springs: a finite stiffness, no lambda.
template <int D>
bool isSoftRow(const Row<D>& row) {
  return row.kind != RowKind::Motor && (row.hertz > 0.0 || row.stiffness > 0.0);
}

// The part of the error C(x-) a hard row is asked to remove: all of an equality's, only
// the violated part of a limit's (a slack rope, an open contact have none: Row.h's isSlack).
template <int D>
double violation(const Row<D>& row) {
  return isSlack(row) ? 0.0 : row.C;
}

// dC/dq of a row in one body's coordinates [linear, angular].
template <int D>
BodyVector<D> bodyJacobian(const Row<D>& row, bool onB) {
  BodyVector<D> J;
  J.template head<D>() = onB ? row.linearB : row.linearA;
  if constexpr (D == 2) {
    J(2) = onB ? row.angularB : row.angularA;
  } else {
    J.template tail<3>() = onB ? row.angularB : row.angularA;
  }
  return J;
}

}  // namespace

template <int D>
struct AvbdSolver<D>::RowOnBody {
  double C = 0.0;        // C*, the error the row drives to 0
  double penalty = 0.0;  // k in use (a soft row's capped at its material stiffness)
  double stiffnessCap = maxPenalty;  // a soft row's material stiffness k
  double lambda = 0.0;   // the dual (0 for a soft row)
  double damping = 0.0;  // a soft row's c (N s/m) and dC/dt
  double rate = 0.0;
  double fmin = 0.0, fmax = 0.0;
  bool soft = false;
  BodyVector<D> J = BodyVector<D>::Zero();
  BodyVector<D> curvature = BodyVector<D>::Zero();

  // f = clamp(k C + lambda + c dC/dt, fmin, fmax)
  double force() const { return std::clamp(penalty * C + lambda + damping * rate, fmin, fmax); }
};

template <int D>
void AvbdSolver<D>::prepare(SolverContext<D>& context) {
  for (Row<D>& row : context.rows) row.bias = 0.0;
}

template <int D>
void AvbdSolver<D>::warmStart(SolverContext<D>& context) {
  const std::span<Row<D>> rows = context.rows;
  const std::span<Body<D>> bodies = context.bodies;
  const double h = context.h;
  const double alpha = context.settings.avbdAlpha, gamma = context.settings.avbdGamma;

  // The rows of each constraint, and the constraints on each body.
  rowStart_.assign(context.constraints.size() + 1, 0);
  bodyStart_.assign(bodies.size() + 1, 0);
  for (size_t c = 0; c < context.constraints.size(); ++c) {
    const Constraint<D>& constraint = *context.constraints[c];
    rowStart_[c + 1] = rowStart_[c] + constraint.rowCount();
    ++bodyStart_[size_t(constraint.bodyA()) + 1];
    ++bodyStart_[size_t(constraint.bodyB()) + 1];
  }
  if (size_t(rowStart_.back()) != rows.size()) throw std::logic_error("avbd: the rows are not the constraints' rows");
  for (size_t b = 0; b < bodies.size(); ++b) bodyStart_[b + 1] += bodyStart_[b];
  bodyConstraints_.resize(size_t(bodyStart_.back()));
  std::vector<int>& fill = adjacencyFill_;
  fill.assign(bodyStart_.begin(), bodyStart_.end() - 1);
  for (size_t c = 0; c < context.constraints.size(); ++c) {
    bodyConstraints_[size_t(fill[size_t(context.constraints[c]->bodyA())]++)] = int(c);
    bodyConstraints_[size_t(fill[size_t(context.constraints[c]->bodyB())]++)] = int(c);
  }

  // Eq. 19: lambda = alpha gamma lambda_prev, k = clamp(gamma k_prev, k_min, k_max). A row
  // new to the solver (a new contact) starts from k_min.
  penalty_.resize(rows.size(), minPenalty);
  force_.resize(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    penalty_[r] = std::clamp(gamma * penalty_[r], minPenalty, maxPenalty);
    force_[r] = isSoftRow(rows[r]) ? 0.0 : alpha * gamma * (-rows[r].lambda / h);
  }

  // y = x- + h v, and the first guess x = y.
  inertialLinear_.resize(bodies.size());
  inertialAngular_.resize(bodies.size());
  bodyUpdate_.assign(bodies.size(), 0.0);
  pose_.assign(bodies.begin(), bodies.end());
  for (size_t b = 0; b < bodies.size(); ++b) {
    inertialLinear_[b] = bodies[b].linearVelocity;
    inertialAngular_[b] = bodies[b].angularVelocity;
    movePose(bodies[b], pose_[b], h);
  }
}

// x = x- + h v, the rotation turned by h w: what World's integrate_positions will do.
template <int D>
void AvbdSolver<D>::movePose(const Body<D>& start, Body<D>& pose, double h) const {
  pose.position = start.position + h * start.linearVelocity;
  if (start.rotates()) {
    pose.rotation = Space<D>::integrate(start.rotation, start.angularVelocity, h);
    pose.updateWorldInertia();
  }
}

// Row r as it acts on one of its bodies, from atPose (the row built at the poses x) and
// the world's row (built at x-: kind, bounds, targets, C(x-)). False for a row nothing
// can move along (a released rope).
template <int D>
bool AvbdSolver<D>::evaluate(const SolverContext<D>& context, size_t r, const Row<D>& atPose, bool onB,
                             RowOnBody& out) const {
  const Row<D>& row = context.rows[r];
  if (row.effectiveMass == 0.0) return false;
  const double h = context.h;
  out.soft = false;
  out.damping = out.rate = 0.0;
  out.curvature.setZero();
  out.stiffnessCap = maxPenalty;
  // Force bounds from the impulse bounds: f = -lambda / h.
  out.fmin = -row.upper / h;
  out.fmax = -row.lower / h;
  if (isVelocityRow(row)) {
    // C = h (J v - target): how far the substep moves along J, past the target speed.
    const double target = row.kind == RowKind::Motor ? row.targetSpeed : 0.0;
    out.C = h * (jacobianTimesVelocity<D>(row, context.bodies) - target);
    out.J = bodyJacobian(row, onB);
    if (row.frictionNormalOffset != 0) {
      // Coulomb: |f_t| <= mu |f_n|, from the normal row's lambda.
      const double limit = row.friction * std::abs(force_[size_t(std::ptrdiff_t(r) + row.frictionNormalOffset)]);
      out.fmin = -limit;
      out.fmax = limit;
    }
    out.lambda = force_[r];
  } else if (isSoftRow(row)) {
    // A spring k, c on C(x): no lambda, the penalty ramps up to k.
    const SpringCoefficients spring = springOf(atPose);
    out.soft = true;
    out.stiffnessCap = spring.k;
    out.damping = spring.c;
    out.rate = jacobianTimesVelocity<D>(atPose, context.bodies);
    out.C = atPose.C - h * row.rate;
    out.J = bodyJacobian(atPose, onB);
    out.curvature = lumpedHessian(atPose, onB);
    out.lambda = 0.0;
  } else {
    // Eq. 18: C* = C(x) - alpha C(x-), a reeling rope's target moved on by h rate.
    out.C = atPose.C - h * row.rate - context.settings.avbdAlpha * violation(row);
    out.J = bodyJacobian(atPose, onB);
    out.curvature = lumpedHessian(atPose, onB);
    out.lambda = force_[r];
  }
  // A soft row's penalty ramps up to its k, as the paper's and the demo's do (starting
  // at k instead measured worse on spring_ratio at 10 iterations: +364 J against -44 J).
  out.penalty = std::min(penalty_[r], out.stiffnessCap);
  return true;
}

// The primal step of one body: (M/h^2 + sum k J^T J + G) dq = -(M/h^2 (x - y) + sum J^T f).
template <int D>
void AvbdSolver<D>::solveBody(SolverContext<D>& context, int b) {
  Body<D>& body = context.bodies[size_t(b)];
  const double h = context.h;
  BodyMatrix<D> lhs = BodyMatrix<D>::Zero();
  BodyVector<D> rhs = BodyVector<D>::Zero();
  const bool moves = body.inverseMass > 0.0;
  bool turns = body.rotates();
  // M/h^2, and M/h^2 (x - y) = M/h (v - v_y).
  if (moves) {
    const double m = 1.0 / body.inverseMass;
    lhs.template topLeftCorner<D, D>().diagonal().setConstant(m / (h * h));
    rhs.template head<D>() = (m / h) * (body.linearVelocity - inertialLinear_[size_t(b)]);
  }
  if constexpr (D == 2) {
    if (turns) {
      const double inertia = 1.0 / body.inverseInertiaWorld;
      lhs(2, 2) = inertia / (h * h);
      rhs(2) = inertia / h * (body.angularVelocity - inertialAngular_[size_t(b)]);
    }
  } else {
    if (turns) {
      const Eigen::Matrix3d& inverse = body.inverseInertiaWorld;
      turns = inverse.determinant() > 0.0;  // a body with a locked axis keeps its rotation
      if (turns) {
        const Eigen::Matrix3d inertia = inverse.inverse();
        lhs.template bottomRightCorner<3, 3>() = inertia / (h * h);
        rhs.template tail<3>() = inertia / h * (body.angularVelocity - inertialAngular_[size_t(b)]);
      }
    }
  }
  std::array<Row<D>, Constraint<D>::maxRows> atPose;
  RowOnBody term;
  for (int k = bodyStart_[size_t(b)]; k < bodyStart_[size_t(b) + 1]; ++k) {
    const size_t c = size_t(bodyConstraints_[size_t(k)]);
    const Constraint<D>& constraint = *context.constraints[c];
    const bool onB = constraint.bodyB() == b;
    constraint.buildRows(pose_, atPose.data());
    for (int j = 0; j < constraint.rowCount(); ++j) {
      if (!evaluate(context, size_t(rowStart_[c] + j), atPose[size_t(j)], onB, term)) continue;
      const double f = term.force();
      // Eq. 13 and 17: the force, its stiffness along J (a damper's c / h with it), and
      // the lumped geometric stiffness.
      rhs += term.J * f;
      lhs += (term.penalty + term.damping / h) * (term.J * term.J.transpose());
      lhs.diagonal() += term.curvature * std::abs(f);
    }
  }
  // A coordinate the body does not have stays where it is.
  constexpr int A = bodyCoordinates<D> - D;
  if (!moves) {
    lhs.template topRows<D>().setZero();
    lhs.template leftCols<D>().setZero();
    lhs.template topLeftCorner<D, D>().setIdentity();
    rhs.template head<D>().setZero();
  }
  if (!turns) {
    lhs.template bottomRows<A>().setZero();
    lhs.template rightCols<A>().setZero();
    lhs.template bottomRightCorner<A, A>().setIdentity();
    rhs.template tail<A>().setZero();
  }
  const BodyVector<D> dq = lhs.ldlt().solve(-rhs);
  body.linearVelocity += dq.template head<D>() / h;
  if constexpr (D == 2) {
    body.angularVelocity += dq(2) / h;
  } else {
    body.angularVelocity += Eigen::Vector3d(dq.template tail<3>() / h);
  }
  bodyUpdate_[size_t(b)] = dq.norm();
  movePose(body, pose_[size_t(b)], h);
}

template <int D>
void AvbdSolver<D>::iterate(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  if (context.trace) {
    jvStart_.resize(context.rows.size());
    for (size_t r = 0; r < context.rows.size(); ++r) jvStart_[r] = jacobianTimesVelocity<D>(context.rows[r], bodies);
  }
  for (size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].isStatic()) continue;  // static or kinematic: moves as its velocity says
    solveBody(context, int(b));
  }
  updateDual(context);
}

// Eq. 11 and 16, at the poses the primal pass left; each row's lambda (N s) becomes -h f.
template <int D>
void AvbdSolver<D>::updateDual(SolverContext<D>& context) {
  const double h = context.h;
  const double beta = context.settings.avbdBeta;
  std::array<Row<D>, Constraint<D>::maxRows> atPose;
  RowOnBody term;
  for (size_t c = 0; c < context.constraints.size(); ++c) {
    const Constraint<D>& constraint = *context.constraints[c];
    constraint.buildRows(pose_, atPose.data());
    for (int j = 0; j < constraint.rowCount(); ++j) {
      const size_t r = size_t(rowStart_[c] + j);
      Row<D>& row = context.rows[r];
      if (!evaluate(context, r, atPose[size_t(j)], false, term)) continue;
      const double f = term.force();
      if (!term.soft) force_[r] = f;
      const bool inside = f > term.fmin && f < term.fmax;
      if (inside) penalty_[r] = std::min(penalty_[r] + beta * std::abs(term.C), term.stiffnessCap);
      const double before = row.lambda;
      row.lambda = -h * f;
      if (context.trace) {
        const double jv = jacobianTimesVelocity<D>(row, context.bodies);
        RowIterationRecord record = rowRecord(context, int(r), row, jvStart_[r], row.lambda - before, !inside, jv);
        record.C = term.C;
        record.penalty = term.penalty;
        record.force = f;
        record.bodyUpdate = std::max(bodyUpdate_[size_t(row.bodyA)], bodyUpdate_[size_t(row.bodyB)]);
        context.trace->record(context.where, record);
      }
    }
  }
}

template <int D>
void AvbdSolver<D>::saveState(std::vector<double>& out) const {
  out.insert(out.end(), penalty_.begin(), penalty_.end());
}

template <int D>
void AvbdSolver<D>::restoreState(std::span<const double> in) {
  for (double k : in) {
    if (!(k >= minPenalty && k <= maxPenalty)) throw std::invalid_argument("avbd: a saved penalty is out of range");
  }
  penalty_.assign(in.begin(), in.end());
}

template class AvbdSolver<2>;
template class AvbdSolver<3>;

}  // namespace tether
