#include "physics/world/World.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <tuple>

#include "physics/body/Gyroscopic.h"
#include "physics/collision/CollisionPass.h"
#include "physics/solvers/RowTargets.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/solvers/WarmStart.h"

namespace tether {

namespace {

template <int D>
std::unique_ptr<Solver<D>> validatedSolver(const WorldSettings<D>& s) {
  if (!(s.dt > 0.0) || !std::isfinite(s.dt)) {
    throw std::invalid_argument("dt must be a positive number of seconds");
  }
  if (s.solver.substeps < 1) throw std::invalid_argument("substeps must be at least 1");
  if (s.solver.iterations < 0) throw std::invalid_argument("iterations must be 0 or more");
  auto solver = makeSolver<D>(s.solver.type);
  if (!solver) throw std::invalid_argument("unknown solver '" + s.solver.type + "'");
  return solver;
}

}  // namespace

template <int D>
World<D>::World(WorldSettings<D> settings)
    : settings_(std::move(settings)), solver_(validatedSolver(settings_)), phase_(firstPhase()) {}

template <int D>
World<D>::World(World&&) noexcept = default;
template <int D>
World<D>& World<D>::operator=(World&&) noexcept = default;
template <int D>
World<D>::~World() = default;

template <int D>
int World<D>::addBody(Body<D> body) {
  body.updateWorldInertia();
  const int index = int(bodies_.size());
  bodyIndexByName_.emplace(body.name, index);
  bodies_.push_back(std::move(body));
  return index;
}

template <int D>
Constraint<D>& World<D>::addConstraint(std::unique_ptr<Constraint<D>> constraint) {
  // The rows of the step under way were laid out for the constraints it started with.
  if (!atStepStart()) throw std::logic_error("constraints can only be added between steps");
  if (!constraint->collideConnected()) joinedPairs_.insert(bodyPairKey(constraint->bodyA(), constraint->bodyB()));
  const int count = constraint->rowsInSolve();
  // The last substep's rows (once there are any) stay readable between steps (the
  // drawing, the solver panel): blank rows for the newcomer, between the other
  // constraints' and the contacts'.
  if (!rows_.empty() && rows_.size() >= size_t(jointRows_)) {
    Row<D> blank;
    blank.bodyA = constraint->bodyA();
    blank.bodyB = constraint->bodyB();
    rows_.insert(rows_.begin() + jointRows_, size_t(count), blank);
  }
  rowOffsets_.push_back(jointRows_);
  jointRows_ += count;
  constraints_.push_back(std::move(constraint));
  rowsLaidOut_ = false;
  return *constraints_.back();
}

template <int D>
void World<D>::removeConstraint(const Constraint<D>& constraint) {
  if (!atStepStart()) throw std::logic_error("constraints can only be removed between steps");
  const auto found = std::find_if(constraints_.begin(), constraints_.end(),
                                  [&](const auto& held) { return held.get() == &constraint; });
  if (found == constraints_.end()) throw std::invalid_argument("the constraint '" + constraint.name() + "' is not this world's");
  const size_t index = size_t(found - constraints_.begin());
  const int first = rowOffsets_[index];
  const int count = constraint.rowsInSolve();
  if (!rows_.empty() && rows_.size() >= size_t(jointRows_)) rows_.erase(rows_.begin() + first, rows_.begin() + first + count);
  constraints_.erase(found);
  rowOffsets_.erase(rowOffsets_.begin() + long(index));
  for (size_t i = index; i < rowOffsets_.size(); ++i) rowOffsets_[i] -= count;
  jointRows_ -= count;
  rebuildJoinedPairs();
  rowsLaidOut_ = false;
}

// The pairs of bodies the constraints keep from colliding, from the constraints as they
// are now (two constraints may join the same pair).
template <int D>
void World<D>::rebuildJoinedPairs() {
  joinedPairs_.clear();
  for (const auto& constraint : constraints_) {
    if (!constraint->collideConnected()) joinedPairs_.insert(bodyPairKey(constraint->bodyA(), constraint->bodyB()));
  }
}

template <int D>
Controller<D>& World<D>::addController(std::unique_ptr<Controller<D>> controller) {
  controllers_.push_back(std::move(controller));
  return *controllers_.back();
}

template <int D>
const Constraint<D>& World<D>::constraintOfRow(int r, int* rowInConstraint) const {
  if (r >= jointRows_) {
    const int k = r - jointRows_;
    if (rowInConstraint) *rowInConstraint = k % D;
    return *contacts()[size_t(k / D)];
  }
  // The last constraint whose first row is at or before r.
  const auto next = std::upper_bound(rowOffsets_.begin(), rowOffsets_.end(), r);
  const size_t c = size_t(next - rowOffsets_.begin()) - 1;
  if (rowInConstraint) *rowInConstraint = r - rowOffsets_[c];
  return *constraints_[c];
}

template <int D>
int World<D>::findBody(std::string_view name) const {
  const auto found = bodyIndexByName_.find(std::string(name));
  return found == bodyIndexByName_.end() ? -1 : found->second;
}

template <int D>
void World<D>::setSettings(const WorldSettings<D>& settings) {
  validatedSolver(settings);
  pendingSettings_ = std::make_unique<WorldSettings<D>>(settings);
  if (atStepStart()) applyPendingSettings();
}

template <int D>
void World<D>::applyPendingSettings() {
  if (!pendingSettings_) return;
  if (pendingSettings_->dt != settings_.dt) {
    timeBase_ = time();
    stepsAtTimeBase_ = stepCount_;
  }
  if (pendingSettings_->solver.type != settings_.solver.type) {
    solver_ = makeSolver<D>(pendingSettings_->solver.type);
  }
  settings_ = *pendingSettings_;
  pendingSettings_.reset();
  if (atStepStart()) phase_ = firstPhase();  // contacts turned on or off
}

// What every step starts with: the settings asked for since the last step, the
// controllers (Controller.h), and the step's contacts.
template <int D>
void World<D>::beginStep() {
  applyPendingSettings();
  for (const auto& controller : controllers_) controller->beforeStep(*this);
  updateContacts();
  brokenInLastStep_.clear();
  stepBegun_ = true;
}

template <int D>
void World<D>::step() {
  do {
    advancePhase();
  } while (!atStepStart());
}

template <int D>
void World<D>::advanceIteration() {
  for (;;) {
    const StepPhase ran = phase_;
    advancePhase();
    if (ran == StepPhase::SolveIteration || ran == StepPhase::SplitIteration || ran == StepPhase::RelaxIteration ||
        ran == StepPhase::ProjectPositions ||
        ran == StepPhase::StoreImpulses) {
      return;
    }
  }
}

template <int D>
void World<D>::advanceSubstep() {
  for (;;) {
    const StepPhase ran = phase_;
    advancePhase();
    if (ran == StepPhase::StoreImpulses) return;
  }
}

template <int D>
void World<D>::advancePhase() {
  switch (phase_) {
    case StepPhase::FindContacts:
      beginStep();
      phase_ = StepPhase::IntegrateVelocities;
      break;
    case StepPhase::IntegrateVelocities:
      if (!stepBegun_) beginStep();  // a scene without contacts: its first phase
      for (const auto& controller : controllers_) controller->beforeSubstep(*this, substepLength());
      integrateVelocities(substepLength());
      phase_ = StepPhase::BuildRows;
      break;
    case StepPhase::BuildRows:
      buildRows(substepLength());
      phase_ = StepPhase::WarmStart;
      break;
    case StepPhase::WarmStart: {
      auto context = solverContext(substepLength());
      solver_->warmStart(context);
      iterationsDone_ = splitDone_ = 0;
      phase_ = settings_.solver.iterations > 0 ? StepPhase::SolveIteration : phaseAfterSolve(0);
      break;
    }
    case StepPhase::SolveIteration: {
      auto context = solverContext(substepLength());
      if (traceSink_) {
        // exact_lambda: the direct answer for these rows from where the solve starts.
        if (iterationsDone_ == 0 && !exactSolve_.solve(rows_, bodies_, exactLambda_)) exactLambda_.clear();
        context.trace = &iterationTrace_;
        context.where = TracePoint{stepCount_ + 1, substep_, iterationsDone_ + 1, "velocity"};
        context.exactLambda = exactLambda_;
      }
      solver_->iterate(context);
      if (traceSink_) iterationTrace_.forward<D>(context.rows, bodies_, *traceSink_);
      if (++iterationsDone_ >= settings_.solver.iterations) phase_ = phaseAfterSolve(0);
      break;
    }
    case StepPhase::SplitIteration: {
      if (splitDone_ == 0) splitImpulse_.begin(rows_, bodies_, settings_.solver, substepLength());
      SolverContext<D> context{splitImpulse_.rows(), bodies_, settings_.solver, substepLength()};
      if (traceSink_) {
        context.trace = &iterationTrace_;
        context.where = TracePoint{stepCount_ + 1, substep_, splitDone_ + 1, "split"};
      }
      solver_->iterate(context);
      if (traceSink_) iterationTrace_.forward<D>(context.rows, bodies_, *traceSink_);
      phase_ = phaseAfterSolve(++splitDone_);
      break;
    }
    case StepPhase::IntegratePositions:
      if (splitImpulse_.active()) {  // x += h (v + v_p), then v_p is dropped
        splitImpulse_.addVelocities(bodies_);
        integratePositions(substepLength());
        splitImpulse_.end(bodies_);
      } else {
        integratePositions(substepLength());
      }
      relaxDone_ = projectionsDone_ = 0;
      phase_ = phaseAfterPositions(0, 0);
      break;
    case StepPhase::RelaxIteration: {
      // The relax pass solves J v = 0 where the bodies are now, so the joints' rows are
      // built again at the poses the positions moved to (J, C, K; each row keeps its
      // lambda), as Box2D v3 relaxes with the current anchors. With the Jacobian of the substep's
      // start, the relax pass pushed each joint along its old direction: on a loaded
      // bridge that fed the swing until the bridge tore (HARD_CASES 5).
      if (relaxDone_ == 0) buildRows(substepLength(), RowLambda::Kept);
      auto context = solverContext(substepLength());
      if (traceSink_) {
        context.trace = &iterationTrace_;
        context.where = TracePoint{stepCount_ + 1, substep_, relaxDone_ + 1, "relax"};
      }
      solver_->relax(context);
      if (traceSink_) iterationTrace_.forward<D>(context.rows, bodies_, *traceSink_);
      phase_ = phaseAfterPositions(++relaxDone_, 0);
      break;
    }
    case StepPhase::ProjectPositions:
      projectPositions();
      phase_ = phaseAfterPositions(relaxDone_, ++projectionsDone_);
      break;
    case StepPhase::StoreImpulses:
      storeImpulses();
      phase_ = StepPhase::IntegrateVelocities;
      if (substep_ + 1 >= settings_.solver.substeps) breakOverloadedConstraints();
      if (++substep_ >= settings_.solver.substeps) {
        substep_ = 0;
        ++stepCount_;
        stepBegun_ = false;
        phase_ = firstPhase();
      }
      break;
  }
}

// After the velocity iterations: split impulse's iterations (when the stabilisation is
// split), then the positions move.
template <int D>
StepPhase World<D>::phaseAfterSolve(int splitDone) const {
  return splitDone < solver_->splitImpulseIterations(settings_.solver) ? StepPhase::SplitIteration
                                                                       : StepPhase::IntegratePositions;
}

// After the positions move: the solver's relax iterations, then its position
// iterations, then the impulses are stored.
template <int D>
StepPhase World<D>::phaseAfterPositions(int relaxDone, int projectionsDone) const {
  if (relaxDone < solver_->relaxIterations(settings_.solver)) return StepPhase::RelaxIteration;
  if (projectionsDone < solver_->positionIterations(settings_.solver)) return StepPhase::ProjectPositions;
  return StepPhase::StoreImpulses;
}

// One position iteration of the solver's (PositionIterations.h), over every constraint
// with rows at the poses as they are now.
template <int D>
void World<D>::projectPositions() {
  PositionContext<D> context{bodies_, rowOwners_, settings_.solver};
  solver_->projectPositions(context);
}

template <int D>
SolverContext<D> World<D>::solverContext(double h) {
  SolverContext<D> context{rows_, bodies_, settings_.solver, h};
  context.constraints = rowOwners_;
  return context;
}

// Damping first, v *= 1 / (1 + h c) (implicit in c, so stable for any h c), then
// v += h (g + F / m) and w += h I^-1 tau, then the gyroscopic term (3D).
// Damping the velocity the body had, before gravity adds its impulse, keeps a body at
// rest exactly at rest: its constraints carry its whole weight, lambda = m g h, as in
// the static answer. (Damping after adding gravity, as Box2D does, would let damping
// carry a fraction h c / (1 + h c) of the weight.)
template <int D>
void World<D>::integrateVelocities(double h) {
  using S = Space<D>;
  for (Body<D>& body : bodies_) {
    if (body.inverseMass > 0.0) {
      body.linearVelocity *= 1.0 / (1.0 + h * body.linearDamping);
      body.linearVelocity += h * (settings_.gravity + body.inverseMass * body.force);
    }
    if (body.rotates()) {
      body.angularVelocity *= 1.0 / (1.0 + h * body.angularDamping);
      body.angularVelocity += h * S::apply(body.inverseInertiaWorld, body.torque);
      applyGyroscopicTerm(body, h);
    }
  }
}

template <int D>
void World<D>::layOutRows() {
  rowOffsets_.resize(constraints_.size());
  int total = 0;
  for (size_t i = 0; i < constraints_.size(); ++i) {
    rowOffsets_[i] = total;
    total += constraints_[i]->rowsInSolve();
  }
  jointRows_ = total;
  rows_.resize(size_t(total) + contacts().size() * size_t(D));
  rowOwners_.clear();
  for (const auto& constraint : constraints_) {
    if (!constraint->broken()) rowOwners_.push_back(constraint.get());
  }
  for (const auto& contact : contacts()) rowOwners_.push_back(contact.get());
  rowsLaidOut_ = true;
}

// Collision detection at the start of the step (ContactManager.h); off, a world runs
// none and has no contacts.
template <int D>
void World<D>::updateContacts() {
  const bool changed = settings_.contacts ? contactManager_.update(bodies_, joinedPairs_, settings_.dt) : contactManager_.clear();
  if (changed) rowsLaidOut_ = false;
}

template <int D>
void World<D>::buildRows(double h, RowLambda lambda) {
  if (!rowsLaidOut_) layOutRows();
  const bool keep = lambda == RowLambda::Kept;
  if (keep) {
    keptLambda_.resize(rows_.size());
    for (size_t r = 0; r < rows_.size(); ++r) keptLambda_[r] = rows_[r].lambda;
  }
  const bool warm = settings_.solver.warmStart && solver_->warmStarts();
  auto build = [&](const Constraint<D>& constraint, Row<D>* rows) {
    constraint.buildRows(bodies_, rows);
    if (!keep) loadWarmStart(constraint, rows, warm);
  };
  for (size_t i = 0; i < constraints_.size(); ++i) {
    if (!constraints_[i]->broken()) build(*constraints_[i], rows_.data() + rowOffsets_[i]);
  }
  if (keep) {
    // Contacts keep the rows they have: their speculative gaps and bounces were set for
    // this substep's motion (a gap measured after it would brake a falling ball early).
    for (size_t r = 0; r < rows_.size(); ++r) rows_[r].lambda = keptLambda_[r];
  } else {
    for (size_t k = 0; k < contacts().size(); ++k) build(*contacts()[k], rows_.data() + jointRows_ + int(k) * D);
    // Bouncing contacts collide one at a time before the solve (CollisionPass.h); their
    // rows' targets then follow the velocities after the collisions. (Once a substep:
    // the relax pass builds the joints' rows again, never the contacts'.)
    const std::span<const Row<D>> contactRows(rows_.data() + jointRows_, contacts().size() * size_t(D));
    if (resolveCollisions<D>(contacts(), contactRows, bodies_, h) > 0) {
      for (size_t k = 0; k < contacts().size(); ++k) contacts()[k]->setBounceTarget(rows_[size_t(jointRows_) + k * D], bodies_);
    }
  }
  auto context = solverContext(h);
  solver_->prepare(context);
  applyRowTargets<D>(rows_, h);
}

// x += h v;  rotation turned by h w (semi-implicit Euler: the new velocity moves the pose).
template <int D>
void World<D>::integratePositions(double h) {
  using S = Space<D>;
  for (Body<D>& body : bodies_) {
    body.position += h * body.linearVelocity;
    if (body.rotates()) {
      body.rotation = S::integrate(body.rotation, body.angularVelocity, h);
      body.updateWorldInertia();
    }
  }
}

template <int D>
void World<D>::storeImpulses() {
  auto store = [&](Constraint<D>& constraint, const Row<D>* rows) { storeWarmStart(constraint, rows, substep_ == 0); };
  for (size_t i = 0; i < constraints_.size(); ++i) {
    Constraint<D>& constraint = *constraints_[i];
    if (!constraint.broken()) {
      store(constraint, rows_.data() + rowOffsets_[i]);
    } else if (substep_ == 0) {  // a broken constraint applies nothing
      constraint.accumulatedImpulse().fill(0.0);
      constraint.lastStepImpulse().fill(0.0);
    }
  }
  for (size_t k = 0; k < contacts().size(); ++k) store(*contacts()[k], rows_.data() + jointRows_ + int(k) * D);
}

// The force and torque of the step just taken, from each row's impulse over the step
// (Solver::rowForce) and the rows' Jacobians (BreakLimit.h).
template <int D>
JointLoad World<D>::constraintLoad(int constraintIndex) const {
  const Constraint<D>& constraint = *constraints_[size_t(constraintIndex)];
  const int count = constraint.rowsInSolve();
  if (count == 0 || rows_.size() < size_t(jointRows_)) return {};
  std::array<double, Constraint<D>::maxRows> forces{};
  for (int j = 0; j < count; ++j) forces[size_t(j)] = solver_->rowForce(constraint.lastStepImpulse()[size_t(j)], settings_.dt);
  return jointLoad(rows_.data() + rowOffsets_[size_t(constraintIndex)], forces.data(), count);
}

// At the end of a step's last substep: every breakable constraint whose load passed its
// limit breaks. It keeps the impulse it broke with (the state file reports it) but
// starts no later substep from it; the rows are laid out again without it at the next
// step. The bodies it joined still do not collide with each other (its two halves
// start in each other's corners).
template <int D>
void World<D>::breakOverloadedConstraints() {
  for (size_t i = 0; i < constraints_.size(); ++i) {
    Constraint<D>& constraint = *constraints_[i];
    if (constraint.broken() || !constraint.breakLimit().breakable()) continue;
    const JointLoad load = constraintLoad(int(i));
    if (!breaksUnder(constraint.breakLimit(), load)) continue;
    if (traceSink_) traceSink_->constraintBroke(TracePoint{stepCount_ + 1, substep_, 0, "break"}, int(i));
    constraint.setBroken(true);
    constraint.accumulatedImpulse().fill(0.0);
    brokenInLastStep_.push_back({int(i), load});
    rowsLaidOut_ = false;
  }
}

template <int D>
bool World<D>::isFinite() const {
  using S = Space<D>;
  for (const Body<D>& body : bodies_) {
    if (!S::allFinite(body.position) || !S::allFinite(body.linearVelocity) ||
        !S::allFinite(body.angularVelocity)) {
      return false;
    }
    if constexpr (D == 2) {
      if (!std::isfinite(body.rotation)) return false;
    } else {
      if (!body.rotation.coeffs().allFinite()) return false;
    }
  }
  return true;
}

template <int D>
WorldState<D> World<D>::saveState() const {
  if (!atStepStart()) throw std::logic_error("a world's state can only be saved between steps");
  WorldState<D> state;
  state.stepCount = stepCount_;
  state.timeBase = timeBase_;
  state.stepsAtTimeBase = stepsAtTimeBase_;
  for (const Body<D>& b : bodies_) {
    state.bodies.push_back({b.position, b.linearVelocity, b.force, b.rotation, b.angularVelocity, b.torque});
  }
  for (const auto& constraint : constraints_) {
    if (constraint->userInput()) continue;  // the user's hand, not the world's
    ConstraintState saved{constraint->accumulatedImpulse(), constraint->lastStepImpulse(), {}, constraint->broken()};
    constraint->saveOwnState(saved.own);
    state.constraints.push_back(std::move(saved));
  }
  for (const auto& contact : contacts()) {
    state.contacts.push_back({contact->bodyA(), contact->bodyB(), contact->feature(), contact->anchorA(),
                              contact->anchorB(), contact->normal(), contact->friction(), contact->restitution(),
                              contact->accumulatedImpulse(), contact->lastStepImpulse()});
  }
  for (const auto& controller : controllers_) controller->saveState(state.controllers.emplace_back());
  solver_->saveState(state.solver);
  return state;
}

template <int D>
void World<D>::restoreState(const WorldState<D>& state) {
  if (!atStepStart()) throw std::logic_error("a world's state can only be restored between steps");
  applyPendingSettings();
  auto mismatch = [](const std::string& what, size_t saved, size_t here) {
    if (saved != here) {
      throw std::invalid_argument("the state has " + std::to_string(saved) + " " + what + ", this world " +
                                  std::to_string(here) + " (a state from another scene?)");
    }
  };
  const auto inputs = std::count_if(constraints_.begin(), constraints_.end(), [](const auto& c) { return c->userInput(); });
  mismatch("bodies", state.bodies.size(), bodies_.size());
  mismatch("constraints", state.constraints.size(), constraints_.size() - size_t(inputs));
  mismatch("controllers", state.controllers.size(), controllers_.size());
  for (const ContactState<D>& c : state.contacts) {
    if (c.bodyA < 0 || c.bodyB < 0 || size_t(c.bodyA) >= bodies_.size() || size_t(c.bodyB) >= bodies_.size()) {
      throw std::invalid_argument("the state has a contact between bodies this world does not have");
    }
  }
  // The state was saved without the user's input: let go of it (the last first).
  for (size_t i = constraints_.size(); i-- > 0;) {
    if (constraints_[i]->userInput()) removeConstraint(*constraints_[i]);
  }
  for (size_t i = 0; i < constraints_.size(); ++i) constraints_[i]->restoreOwnState(state.constraints[i].own);
  solver_->restoreState(state.solver);
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const BodyState<D>& saved = state.bodies[i];
    Body<D>& b = bodies_[i];
    b.position = saved.position;
    b.rotation = saved.rotation;
    b.linearVelocity = saved.linearVelocity;
    b.angularVelocity = saved.angularVelocity;
    b.force = saved.force;
    b.torque = saved.torque;
    b.updateWorldInertia();
  }
  bool brokenChanged = false;
  for (size_t i = 0; i < constraints_.size(); ++i) {
    constraints_[i]->accumulatedImpulse() = state.constraints[i].warmStart;
    constraints_[i]->lastStepImpulse() = state.constraints[i].lastStep;
    brokenChanged = brokenChanged || constraints_[i]->broken() != state.constraints[i].broken;
    constraints_[i]->setBroken(state.constraints[i].broken);
  }
  typename ContactManager<D>::Contacts contacts;
  for (const ContactState<D>& c : state.contacts) {
    auto contact = std::make_unique<ContactConstraint<D>>(ContactManager<D>::contactName(bodies_[size_t(c.bodyA)].name, bodies_[size_t(c.bodyB)].name, c.feature),
                                                          c.bodyA, c.bodyB, c.anchorA, c.anchorB, c.normal, c.friction,
                                                          c.restitution, c.feature);
    contact->accumulatedImpulse() = c.warmStart;
    contact->lastStepImpulse() = c.lastStep;
    contacts.push_back(std::move(contact));
  }
  contactManager_.restore(std::move(contacts));
  // Controllers last: they may read (or, as a terrain does, change) the restored world.
  for (size_t i = 0; i < controllers_.size(); ++i) controllers_[i]->restoreState(*this, state.controllers[i]);
  rowsLaidOut_ = false;
  brokenInLastStep_.clear();
  // rowOffset() and rows() follow the broken constraints at once (a drawing between steps).
  if (brokenChanged) layOutRows();
  stepCount_ = state.stepCount;
  timeBase_ = state.timeBase;
  stepsAtTimeBase_ = state.stepsAtTimeBase;
}

template class World<2>;
template class World<3>;

}  // namespace tether
