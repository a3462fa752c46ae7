#pragma once
// Split impulse (Catto, "Fast and Simple Physics using Sequential Impulses", GDC 2006;
// Bullet's btSequentialImpulseConstraintSolver with splitImpulse on): the position
// correction is taken out of the velocity solve, so the impulse that corrects C never
// comes back at the next warm start.
//
//   velocity rows   J v + 0 = 0           lambda warm started, stored (no bias)
//   position rows   J v_p + (beta / h) C = 0   over pseudo-velocities v_p that start at
//                   0 every substep, lambda_p from 0, never stored
//   positions       x += h (v + v_p), then v_p is dropped
//
// Why: with Baumgarte the bias impulse (beta / h) C ends up in lambda; the warm start
// applies it again next substep, and a solver that does not converge within the
// substep (few Gauss-Seidel iterations, under-relaxed Jacobi) takes out only part of
// it. The stale push feeds back with a delay: on a loaded chain at M = 1000 Gauss-Seidel
// with warm starting blows up, and more iterations per step do not help until the solve
// converges (HARD_CASES P3). With the split, the velocity rows hold the load (their
// lambda is the weight, warm started) and the position rows only move the bodies.
//
// The position rows are a copy of the substep's rows with lambda 0, the Baumgarte bias
// of their C, and the rows that are not position corrections (friction, motors,
// springs) switched off (effective mass 0: their every increment is 0). The World
// runs the solver's own iterate() over them with the bodies' velocities swapped for
// the pseudo-velocities (phase split_impulse, StepPhase.h).

#include <span>
#include <vector>

#include "physics/body/Body.h"
#include "physics/constraints/Row.h"
#include "physics/solvers/Baumgarte.h"
#include "physics/solvers/SolverSettings.h"

namespace tether {

template <int D>
class SplitImpulse {
 public:
  using Vec = typename Space<D>::Vec;
  using Angular = typename Space<D>::Angular;

  // The position rows from the velocity rows as the velocity iterations left them, and
  // the bodies' velocities set aside (the bodies then carry v_p = 0).
  void begin(std::span<const Row<D>> velocityRows, std::span<Body<D>> bodies, const SolverSettings& settings,
             double h) {
    rows_.assign(velocityRows.begin(), velocityRows.end());
    for (Row<D>& row : rows_) {
      row.lambda = 0.0;
      row.softness = 0.0;
      if (setsItsOwnTarget(row) || row.frictionNormalOffset != 0) {
        row.effectiveMass = 0.0;
        row.bias = 0.0;
      } else {
        row.bias = baumgarteBias(row.kind, row.C, settings.beta, settings.slop, h);
      }
    }
    linear_.resize(bodies.size());
    angular_.resize(bodies.size());
    for (size_t b = 0; b < bodies.size(); ++b) {
      linear_[b] = bodies[b].linearVelocity;
      angular_[b] = bodies[b].angularVelocity;
      bodies[b].linearVelocity = Space<D>::zeroVec();
      bodies[b].angularVelocity = Space<D>::zeroAngular();
    }
    active_ = true;
  }

  bool active() const { return active_; }
  std::span<Row<D>> rows() { return rows_; }

  // Before the positions move: each body's velocity becomes v + v_p.
  void addVelocities(std::span<Body<D>> bodies) const {
    for (size_t b = 0; b < bodies.size(); ++b) {
      bodies[b].linearVelocity += linear_[b];
      bodies[b].angularVelocity += angular_[b];
    }
  }

  // After the positions moved: v_p is dropped, each body keeps v.
  void end(std::span<Body<D>> bodies) {
    for (size_t b = 0; b < bodies.size(); ++b) {
      bodies[b].linearVelocity = linear_[b];
      bodies[b].angularVelocity = angular_[b];
    }
    active_ = false;
  }

 private:
  std::vector<Row<D>> rows_;
  std::vector<Vec> linear_;
  std::vector<Angular> angular_;
  bool active_ = false;
};

}  // namespace tether
