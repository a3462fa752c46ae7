#include "sandbox/bench/TetherSimulation.h"

#include <chrono>

namespace tether::sandbox {

namespace {

// Which part of the step a phase belongs to: the velocity solve (warm start and the
// iterations), the rest of the solver (split impulse, relax and position iterations), or neither.
enum class Part { Other, Velocity, Positions };

Part partOf(StepPhase phase) {
  switch (phase) {
    case StepPhase::WarmStart:
    case StepPhase::SolveIteration: return Part::Velocity;
    case StepPhase::SplitIteration:
    case StepPhase::RelaxIteration:
    case StepPhase::ProjectPositions: return Part::Positions;
    default: return Part::Other;
  }
}

}  // namespace

template <int D>
TetherSimulation<D>::TetherSimulation(World<D> world, const Contender& contender, const Effort& effort)
    : world_(std::move(world)) {
  WorldSettings<D> settings = world_.settings();
  settings.solver.type = contender.solver;
  if (!contender.order.empty()) settings.solver.order = choiceNamed(contender.order, rowOrderNames).value();
  settings.solver.iterations = effort.iterations;
  settings.solver.substeps = effort.substeps;
  if (effort.positionIterations > 0) settings.solver.positionIterations = effort.positionIterations;
  world_.setSettings(settings);
}

template <int D>
void TetherSimulation<D>::step() {
  if (!profiling_) {
    world_.step();
    return;
  }
  using Clock = std::chrono::steady_clock;
  Part part = Part::Other;
  Clock::time_point since{};
  auto close = [&](Clock::time_point now) {
    const double seconds = std::chrono::duration<double>(now - since).count();
    seconds_.solver += seconds;
    if (part == Part::Velocity) seconds_.velocity += seconds;
  };
  do {
    const Part next = partOf(world_.phase());
    if (next != part) {
      const Clock::time_point now = Clock::now();
      if (part != Part::Other) close(now);
      part = next;
      since = now;
    }
    world_.advancePhase();
  } while (!world_.atStepStart());
  if (part != Part::Other) close(Clock::now());
}

template <int D>
void TetherSimulation<D>::copyState(World<D>& mirror) const {
  const auto from = world_.bodies();
  const auto to = mirror.bodies();
  for (size_t i = 0; i < from.size() && i < to.size(); ++i) {
    to[i].position = from[i].position;
    to[i].rotation = from[i].rotation;
    to[i].linearVelocity = from[i].linearVelocity;
    to[i].angularVelocity = from[i].angularVelocity;
  }
}

template class TetherSimulation<2>;
template class TetherSimulation<3>;

}  // namespace tether::sandbox
