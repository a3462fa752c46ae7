#pragma once
// Solver<D>: the one interface every solver implements. The world calls it in phases
// (see world/StepPhase.h), one call per phase, so a caller can stop between any two
// iterations and read the rows:
//
//   prepare   rows have J, C, K from the constraints: set the bias b of each row
//   warmStart apply the impulses the rows start with (lambda from the last substep)
//   iterate   one iteration over all rows
//
// Virtual calls happen once per phase, never per row.

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/constraints/Row.h"
#include "physics/solvers/Baumgarte.h"
#include "physics/solvers/PositionIterations.h"
#include "physics/solvers/SolverSettings.h"
#include "physics/solvers/TraceSink.h"
#include "physics/solvers/WarmStart.h"

namespace tether {

template <int D>
struct SolverContext {
  std::span<Row<D>> rows;
  std::span<Body<D>> bodies;
  const SolverSettings& settings;
  double h;  // substep length, seconds
  TraceSink* trace = nullptr;  // when set, iterate() reports every row to it
  TracePoint where{};          // the step, substep and iteration being solved
  // The exact solution of these rows at the start of the solve, when the trace wants
  // it (empty otherwise): solvers copy it into their records.
  std::span<const double> exactLambda{};
  // The constraints that own the rows, in row order (joints, then contacts), for a
  // solver that builds rows again at poses of its own (AVBD).
  std::span<const Constraint<D>* const> constraints{};
};

template <int D>
class Solver {
 public:
  virtual ~Solver() = default;
  virtual const char* name() const = 0;

  // What "auto" stabilisation is for this solver, and the stabilisation it uses.
  // Baumgarte, unless the solver says otherwise (Jacobi: split impulse).
  virtual Stabilisation automaticStabilisation() const { return Stabilisation::Baumgarte; }
  Stabilisation stabilisation(const SolverSettings& settings) const {
    return settings.stabilisation == Stabilisation::Auto ? automaticStabilisation() : settings.stabilisation;
  }

  // Default stabilisation, as the settings choose: Baumgarte with beta and slop, or no
  // bias at all ("none", "position"; a slack limit keeps its speculative bias C / h).
  virtual void prepare(SolverContext<D>& context) {
    const bool baumgarte = stabilisation(context.settings) == Stabilisation::Baumgarte;
    const double beta = baumgarte ? context.settings.beta : 0.0;
    const double slop = baumgarte ? context.settings.slop : 0.0;
    for (Row<D>& row : context.rows) row.bias = baumgarteBias(row.kind, row.C, beta, slop, context.h);
  }

  // Each row starts from the lambda it was given (the previous substep's when warm
  // starting, 0 otherwise): apply J^T lambda so the velocities agree with it
  // (WarmStart.h). A solver without warm starting gets lambda = 0 for every row.
  virtual bool warmStarts() const { return true; }
  virtual void warmStart(SolverContext<D>& context) { applyWarmStart<D>(context.rows, context.bodies); }

  virtual void iterate(SolverContext<D>& context) = 0;

  // The force (N, or torque in N m) a row applied over a step of length dt, from the sum
  // of its lambda over the step's substeps (Constraint::lastStepImpulse): what breakable
  // constraints are measured by (BreakLimit.h). Every solver here keeps lambda as an
  // impulse (XPBD too: it divides its position update by h), so F = sum lambda / dt. A
  // solver whose lambda is something else (a force already) overrides this one function.
  virtual double rowForce(double stepImpulse, double dt) const { return stepImpulse / dt; }

  // Velocity iterations without bias after the positions have moved (soft step's relax
  // pass); most solvers have none.
  virtual int relaxIterations(const SolverSettings&) const { return 0; }
  virtual void relax(SolverContext<D>&) {}

  // What the solver keeps from one substep to the next (a shuffled order's generator),
  // for saving and restoring a world's state (WorldState.h); most keep nothing.
  virtual void saveState(std::vector<double>& /*out*/) const {}
  virtual void restoreState(std::span<const double> in) {
    if (!in.empty()) throw std::invalid_argument(std::string("the ") + name() + " solver keeps no state");
  }

  // Position iterations after the positions have moved (PositionIterations.h): how many,
  // and one of them. By default nonlinear Gauss-Seidel, with "position" stabilisation.
  virtual int positionIterations(const SolverSettings& settings) const {
    return stabilisation(settings) == Stabilisation::Position ? settings.positionIterations : 0;
  }
  virtual void projectPositions(PositionContext<D>& context) { nonlinearGaussSeidelIteration(context); }

  // Split impulse ("split" stabilisation, SplitImpulse.h): after the velocity
  // iterations (solved without bias), this many iterations of the same solver over the
  // position-correcting rows, on pseudo-velocities that move the positions once and
  // are never warm started. By default as many as the velocity iterations; the solvers
  // with a stabilisation of their own (soft step, XPBD, the tutorial's) have none.
  virtual int splitImpulseIterations(const SolverSettings& settings) const {
    return stabilisation(settings) == Stabilisation::Split ? settings.iterations : 0;
  }
};

}  // namespace tether
