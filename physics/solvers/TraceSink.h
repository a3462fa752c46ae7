#pragma once
// The solver trace: what one row did in one iteration, in the tutorial's symbols, for
// a caller that wants to watch the solver converge (the CSV trace, the solver panel).
//
//   C              position error of the row
//   jvBefore       J v as the row saw it (Gauss-Seidel: after the rows before it)
//   bias           b (Baumgarte: -beta C / h)
//   effectiveMass  1 / (J M^-1 J^T)
//   deltaLambda    the impulse this iteration added, after clamping
//   lambda         the accumulated impulse after it; lower <= lambda <= upper
//   clamped        whether the clamp changed the unclamped lambda
//   jvAfter        J v right after the row's update (0 - b for a row that converged)
//   residual       |J v + b + gamma lambda| of the row at the end of the iteration, after
//                  every row of the sweep has moved the velocities (0 for a row the clamp
//                  holds at a bound it is pushed against): what the iteration left of the
//                  row's equation, which falls as the solver converges. (Right after its
//                  own update a Gauss-Seidel row's residual is 0 by construction.)
//   exactLambda    the exact solution of the same rows at the start of the solve (the
//                  direct solver's answer), NaN when not computed
//   penalty        a penalty solver's stiffness k on the row (AVBD), NaN for the others
//   force          the row's force f = clamp(k C + lambda) after the iteration (AVBD:
//                  its lambda is -h f), NaN for the others
//   bodyUpdate     |dq| of the row's two bodies in the iteration's primal block solves
//                  (AVBD: the larger of the two), NaN for the others
//
// A solver reports rows only when a sink is attached (SolverContext::trace); without one
// it runs its plain loop, so the trace costs nothing when nobody reads it.

#include <limits>

namespace tether {

struct RowIterationRecord {
  int row = 0;  // index into World::rows()
  double C = 0.0;
  double jvBefore = 0.0;
  double bias = 0.0;
  double effectiveMass = 0.0;
  double deltaLambda = 0.0;
  double lambda = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  bool clamped = false;
  double jvAfter = 0.0;
  double residual = std::numeric_limits<double>::quiet_NaN();
  double exactLambda = std::numeric_limits<double>::quiet_NaN();
  double penalty = std::numeric_limits<double>::quiet_NaN();
  double force = std::numeric_limits<double>::quiet_NaN();
  double bodyUpdate = std::numeric_limits<double>::quiet_NaN();
};

// Where in the step a record was made. step counts from 1 (the step being taken),
// substep from 0, iteration from 1 within each substep.
struct TracePoint {
  long step = 0;
  int substep = 0;
  int iteration = 0;
  const char* phase = "velocity";  // "velocity" iterations of the solve, "split", "relax", or "break"
};

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void record(const TracePoint& where, const RowIterationRecord& row) = 0;
  // A breakable constraint broke at the end of the step (BreakLimit.h): called once per
  // constraint, with `where` the step's last substep and phase "break", before the world
  // lays out its rows without it. Its rows are still in World::rows() at their places.
  virtual void constraintBroke(const TracePoint& /*where*/, int /*constraintIndex*/) {}
};

}  // namespace tether
