#pragma once
// The step as named phases (after Box2D v3's solver stages). Once per step, in a scene
// with contacts (a scene without them runs no collision detection, and has no such phase):
//
//   FindContacts         collision detection: the step's contacts (ContactManager.h)
//
// Then per substep h = dt / S:
//
//   IntegrateVelocities  v += h (g + F/m), damping, gyroscopic term (3D)
//   BuildRows            each constraint writes its rows (J, C, K); bouncing contacts
//                        collide one at a time (CollisionPass.h); the solver sets b
//   WarmStart            rows start from last substep's lambda (or 0), J^T lambda applied
//   SolveIteration       one solver iteration over all rows; repeated K times
//   SplitIteration       with split impulse only: one iteration of the solver over the
//                        position rows, on pseudo-velocities (SplitImpulse.h); K times
//   IntegratePositions   x += h v, rotation turned by h w (semi-implicit Euler)
//   RelaxIteration       velocity iterations without bias (soft step); R times, often 0
//   ProjectPositions     one nonlinear Gauss-Seidel position iteration (position
//                        projection); P times, often 0
//   StoreImpulses        lambda kept for warm starting the next substep
//
// World::advancePhase() runs exactly one of these (one iteration for SolveIteration);
// World::step() is the loop over them.

namespace tether {

enum class StepPhase {
  FindContacts,
  IntegrateVelocities,
  BuildRows,
  WarmStart,
  SolveIteration,
  SplitIteration,
  IntegratePositions,
  RelaxIteration,
  ProjectPositions,
  StoreImpulses,
};

inline const char* stepPhaseName(StepPhase phase) {
  switch (phase) {
    case StepPhase::FindContacts: return "find_contacts";
    case StepPhase::IntegrateVelocities: return "integrate_velocities";
    case StepPhase::BuildRows: return "build_rows";
    case StepPhase::WarmStart: return "warm_start";
    case StepPhase::SolveIteration: return "solve";
    case StepPhase::SplitIteration: return "split_impulse";
    case StepPhase::IntegratePositions: return "integrate_positions";
    case StepPhase::RelaxIteration: return "relax";
    case StepPhase::ProjectPositions: return "project_positions";
    case StepPhase::StoreImpulses: return "store_impulses";
  }
  return "?";
}

}  // namespace tether
