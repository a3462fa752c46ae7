#pragma once
// AVBD, Augmented Vertex Block Descent (Giles, Diaz and Yuksel, SIGGRAPH 2025, and the
// authors' public 2D demo): a position-level solver that walks over bodies, not rows.
//
// The substep is the minimisation of an energy over the poses x it ends at:
//
//   E(x) = 1/(2 h^2) |x - y|_M^2 + sum_j E_j(x),   y = x- + h v  (the inertial pose:
//          v already has h g and the forces in it, World's integrate_velocities)
//
// with each row j a spring of penalty k_j on C_j plus the row's Lagrange multiplier
// lambda_j (a force, N):  f_j = clamp(k_j C_j(x) + lambda_j, fmin_j, fmax_j).
// Each iteration is
//
//   primal  for each body in turn, the others held where they are: one Newton step on E
//           in the body's own coordinates q = [x, theta] (3 in 2D, 6 in 3D),
//             (M/h^2 + sum_j k_j J_j^T J_j + G_j) dq = -(M/h^2 (x - y) + sum_j J_j^T f_j)
//           J_j = dC_j/dq at the poses as they are now, G_j = the row's diagonally lumped
//           curvature times |f_j| (GeometricStiffness.h); the 3x3 or 6x6 block is SPD and
//           solved by LDL^T
//   dual    for each row, at the new poses:
//             lambda_j = clamp(k_j C_j + lambda_j, fmin, fmax)          (Eq. 11)
//             k_j = min(k_j + beta |C_j|, k_max)  while lambda_j is inside its bounds (16)
//
// Hard rows (joints, limits, contacts) use C* = C(x) - alpha C(x-) (Eq. 18): the substep
// removes the fraction 1 - alpha of the error it starts with (only the violated part of
// a limit's), which is what keeps AVBD from injecting energy. Soft rows (springs, a
// finite stiffness k) have no lambda: f = k C + c dC/dt, with the penalty ramped up to k.
// Velocity-level rows (motors, friction) measure the substep's motion along J:
// C = h (J v - target), J from the start of the substep.
//
// Warm start (Eq. 19): lambda = alpha gamma lambda_prev, k = clamp(gamma k_prev, k_min,
// k_max). The velocities are BDF1, v = (x - x-) / h: the solver keeps the poses it
// iterates on as x = x- + h v, so it iterates on v, and World's integrate_positions then
// lands exactly on its x (the 3D rotation as q- turned by h w: a small-rotation update).
//
// Over Tether's rows: the force f (N) is the negative of a row's impulse per second
// (the row's lambda, in N s, is -h f), so fmin = -upper / h, fmax = -lower / h.
// Restitution (a contact's bounce) is not modelled: AVBD's contacts are inelastic.

#include <vector>

#include "physics/solvers/GeometricStiffness.h"
#include "physics/solvers/Solver.h"

namespace tether {

template <int D>
class AvbdSolver final : public Solver<D> {
 public:
  static constexpr double minPenalty = 1.0;     // k_min, N/m (the demo's PENALTY_MIN)
  static constexpr double maxPenalty = 1e10;    // k_max of a hard row, N/m

  const char* name() const override { return "avbd"; }
  // No bias: AVBD corrects positions through C* itself.
  void prepare(SolverContext<D>& context) override;
  // Loads lambda and the penalties (decayed), the inertial velocities, the body-to-row map.
  void warmStart(SolverContext<D>& context) override;
  void iterate(SolverContext<D>& context) override;
  // The poses are AVBD's own: no position iterations after it.
  int positionIterations(const SolverSettings&) const override { return 0; }
  // No split impulse either: its C* (alpha) is its stabilisation, and its rows are rebuilt
  // from the constraints at its own poses.
  int splitImpulseIterations(const SolverSettings&) const override { return 0; }

  // The penalty of every row, kept from substep to substep.
  void saveState(std::vector<double>& out) const override;
  void restoreState(std::span<const double> in) override;

  // The last iteration's primal update of each body, |dq| (m and rad together), for the
  // trace and the solver panel.
  std::span<const double> bodyUpdates() const { return bodyUpdate_; }
  std::span<const double> penalties() const { return penalty_; }

 private:
  // What a row contributes to one body: C*, dC/dq of that body, and its curvature.
  struct RowOnBody;
  bool evaluate(const SolverContext<D>& context, size_t r, const Row<D>& atPose, bool onB, RowOnBody& out) const;
  void solveBody(SolverContext<D>& context, int body);
  void updateDual(SolverContext<D>& context);
  void movePose(const Body<D>& start, Body<D>& pose, double h) const;

  std::vector<double> penalty_;      // k per row
  std::vector<double> force_;        // lambda per row (N): the dual variable
  std::vector<Body<D>> pose_;        // x = x- + h v, the poses being iterated on
  std::vector<typename Space<D>::Vec> inertialLinear_;  // v of y = x- + h v
  std::vector<typename Space<D>::Angular> inertialAngular_;
  std::vector<double> bodyUpdate_;   // |dq| of each body in the last iteration
  // Which constraints act on each body: constraints_[bodyStart_[b] .. bodyStart_[b+1]).
  std::vector<int> bodyStart_, bodyConstraints_;
  std::vector<int> rowStart_;        // the first row of each constraint
  std::vector<int> adjacencyFill_;   // scratch for building bodyConstraints_
  std::vector<double> jvStart_;      // J v of each row as the iteration starts (traced)
};

}  // namespace tether
