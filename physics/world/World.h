#pragma once
// World<D>: bodies, constraints, the solver, and the step as named phases.
//
// step() advances the world by dt. advancePhase() advances it by one phase of the step
// (one solver iteration during the solve), so a caller (the solver panel, the trace, a
// test) can stop inside the solver and read every row; step() is nothing but the loop
// over advancePhase(), so both give bit-identical results.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "physics/body/Body.h"
#include "physics/collision/ContactConstraint.h"
#include "physics/collision/ContactFinder.h"
#include "physics/collision/ContactManager.h"
#include "physics/constraints/Constraint.h"
#include "physics/world/Controller.h"
#include "physics/solvers/ExactRowSolve.h"
#include "physics/solvers/IterationTrace.h"
#include "physics/solvers/Solver.h"
#include "physics/solvers/SplitImpulse.h"
#include "physics/world/StepPhase.h"
#include "physics/world/WorldState.h"

namespace tether {

template <int D>
struct WorldSettings {
  typename Space<D>::Vec gravity = Space<D>::zeroVec();
  double dt = 1.0 / 60.0;
  SolverSettings solver;
  // Collision detection (contacts as constraints) at the start of every step. Off, a
  // world runs no collision detection at all.
  bool contacts = false;
};

template <int D>
class World {
 public:
  // Throws std::invalid_argument for settings no world can run (unknown solver,
  // dt <= 0, fewer than 1 substep, negative iterations).
  explicit World(WorldSettings<D> settings = {});
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  ~World();

  // Returns the new body's index.
  int addBody(Body<D> body);
  // Between steps only (throws std::logic_error inside a step). Its rows follow the
  // other constraints' (before the contacts'); until the next step builds them, rows()
  // holds blank ones for it (lambda 0).
  Constraint<D>& addConstraint(std::unique_ptr<Constraint<D>> constraint);
  // Between steps only (throws std::logic_error inside a step, std::invalid_argument for
  // a constraint that is not this world's); the constraint is destroyed. Its rows leave
  // rows(); every other row keeps its place relative to the rest and its values, and
  // every other constraint its warm-start impulses, so the next step goes on as if it had
  // never been there. The bodies it joined collide again unless another constraint still
  // joins them. What a caller holding constraint indices must do:
  //   - indices past the removed one (a highlight, the solver panel's selection, a
  //     rowOffset) move down by one: shift or drop them;
  //   - a TraceLineSink (run --trace, Python's trace) names the rows when it is made:
  //     make it again (the solver lab names them again at the next step by itself);
  //   - pointers to the other constraints stay valid (each is held by pointer), but a
  //     constraint a controller holds (the ninja rope's rope) must not be removed.
  void removeConstraint(const Constraint<D>& constraint);

  std::span<Body<D>> bodies() { return bodies_; }
  std::span<const Body<D>> bodies() const { return bodies_; }
  std::span<const std::unique_ptr<Constraint<D>>> constraints() const { return constraints_; }
  // The contacts of the current step, made by collision detection as the step starts;
  // their rows follow the constraints' rows.
  std::span<const std::unique_ptr<ContactConstraint<D>>> contacts() const { return contactManager_.contacts(); }
  // The constraint (joint or contact) that owns row r of rows(), and the row's index in it.
  const Constraint<D>& constraintOfRow(int r, int* rowInConstraint = nullptr) const;

  // Runs at the start of every step (see Controller.h); the world owns it.
  Controller<D>& addController(std::unique_ptr<Controller<D>> controller);
  std::span<const std::unique_ptr<Controller<D>>> controllers() const { return controllers_; }
  // -1 when there is no body of that name.
  int findBody(std::string_view name) const;

  const WorldSettings<D>& settings() const { return settings_; }
  // Validated now (throws like the constructor). Applied at once between steps, else at
  // the start of the next step, so a step never changes its settings half-way.
  void setSettings(const WorldSettings<D>& settings);

  // --- stepping ---------------------------------------------------------------------
  void step();          // finish the current step (all of it, when between steps)
  void advancePhase();  // run the phase at the cursor and move the cursor on
  // Run phases up to and including the next solver iteration; in a substep with no
  // iterations, to the end of that substep.
  void advanceIteration();
  void advanceSubstep();  // run phases to the end of the current substep

  // Between steps: the step's first phase (find_contacts in a scene with contacts,
  // integrate_velocities otherwise) not yet run.
  bool atStepStart() const { return substep_ == 0 && !stepBegun_; }
  StepPhase phase() const { return phase_; }  // the phase advancePhase() runs next
  int substep() const { return substep_; }    // 0-based substep within the step
  int iterationsDone() const { return iterationsDone_; }  // in the current substep
  long stepCount() const { return stepCount_; }           // whole steps completed
  double time() const { return timeBase_ + double(stepCount_ - stepsAtTimeBase_) * settings_.dt; }
  double substepLength() const { return settings_.dt / settings_.solver.substeps; }

  // The rows of the current substep (valid after BuildRows).
  std::span<const Row<D>> rows() const { return rows_; }
  // Reports every row of every solver iteration to sink (nullptr: none, the default).
  // The world does not own the sink.
  void setTraceSink(TraceSink* sink) { traceSink_ = sink; }
  // Index of a constraint's first row in rows().
  int rowOffset(int constraintIndex) const { return rowOffsets_[constraintIndex]; }
  const Solver<D>& solver() const { return *solver_; }

  // True when every body's pose and velocity is finite.
  bool isFinite() const;

  // --- state (WorldState.h) --------------------------------------------------------
  // Between steps only (throw std::logic_error inside a step). restoreState takes a state
  // saved from a world of the same scene and throws std::invalid_argument when it does
  // not fit (other bodies, constraints, controllers or solver); the world then steps on
  // exactly as the one it was saved from.
  // Constraints of the user's input (Constraint::userInput: a mouse grab) are not part
  // of a state: saveState leaves them out, and restoreState removes the ones the world
  // has (after checking the state fits), so the world is the one saved, without a grab.
  WorldState<D> saveState() const;
  void restoreState(const WorldState<D>& state);

 private:
  void applyPendingSettings();
  void beginStep();
  StepPhase firstPhase() const { return settings_.contacts ? StepPhase::FindContacts : StepPhase::IntegrateVelocities; }
  void layOutRows();
  void rebuildJoinedPairs();
  void integrateVelocities(double h);
  // Where the rows' lambda starts: from the warm start (a substep's first build), or
  // where it is (rows built again inside a substep, at poses that have moved).
  enum class RowLambda { FromWarmStart, Kept };
  void buildRows(double h, RowLambda lambda = RowLambda::FromWarmStart);
  void integratePositions(double h);
  void storeImpulses();
  void updateContacts();
  void projectPositions();
  StepPhase phaseAfterPositions(int relaxDone, int projectionsDone) const;
  StepPhase phaseAfterSolve(int splitDone) const;
  SolverContext<D> solverContext(double h);

  WorldSettings<D> settings_;
  std::unique_ptr<WorldSettings<D>> pendingSettings_;
  std::unique_ptr<Solver<D>> solver_;
  std::vector<Body<D>> bodies_;
  std::unordered_map<std::string, int> bodyIndexByName_;  // first body of each name
  std::vector<std::unique_ptr<Constraint<D>>> constraints_;
  std::vector<std::unique_ptr<Controller<D>>> controllers_;
  std::unordered_set<std::uint64_t> joinedPairs_;  // bodies a constraint keeps apart
  ContactManager<D> contactManager_;
  std::vector<int> rowOffsets_;  // kept in step with constraints_ as they come and go
  int jointRows_ = 0;  // rows of constraints_; the contacts' rows come after
  TraceSink* traceSink_ = nullptr;
  IterationTrace iterationTrace_;  // an iteration's records, passed on with their residuals
  // With a trace sink: the exact solution of each substep's rows, for exact_lambda.
  ExactRowSolve<D> exactSolve_;
  std::vector<double> exactLambda_;
  std::vector<Row<D>> rows_;
  std::vector<const Constraint<D>*> rowOwners_;  // the constraints with rows, in row order
  std::vector<double> keptLambda_;
  SplitImpulse<D> splitImpulse_;  // the position rows and the velocities set aside  // buildRows(RowLambda::Kept)'s copy of every row's lambda
  bool rowsLaidOut_ = true;

  StepPhase phase_ = StepPhase::IntegrateVelocities;
  int substep_ = 0;
  bool stepBegun_ = false;  // the step's pending settings, controllers and contacts are done
  int iterationsDone_ = 0;
  int splitDone_ = 0;
  int relaxDone_ = 0;
  int projectionsDone_ = 0;
  long stepCount_ = 0;
  double timeBase_ = 0.0;  // time() = timeBase_ + (steps since) * dt, exact for fixed dt
  long stepsAtTimeBase_ = 0;
};

extern template class World<2>;
extern template class World<3>;

}  // namespace tether
