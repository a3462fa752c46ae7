#include "physics/world/WorldHistory.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tether {

namespace {

template <typename T>
size_t heapBytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

size_t heapBytes(const std::string& s) {
  // Short strings live inside the object (small-string optimisation).
  return s.capacity() > sizeof(std::string) ? s.capacity() + 1 : 0;
}

}  // namespace

template <int D>
size_t WorldHistory<D>::estimateBytes(const WorldState<D>& state, const WorldSettings<D>& settings) {
  size_t bytes = sizeof(Kept) + heapBytes(state.bodies) + heapBytes(state.constraints) + heapBytes(state.contacts) +
                 heapBytes(state.controllers) + heapBytes(state.solver);
  for (const ConstraintState& c : state.constraints) bytes += heapBytes(c.own);
  for (const OwnState& c : state.controllers) bytes += heapBytes(c);
  bytes += heapBytes(settings.solver.type);
  return bytes;
}

template <int D>
void WorldHistory<D>::record(const World<D>& world) {
  WorldState<D> state = world.saveState();  // throws inside a step
  // Exactly as much memory as the numbers need: the estimate is then what is held.
  state.bodies.shrink_to_fit();
  state.constraints.shrink_to_fit();
  for (ConstraintState& c : state.constraints) c.own.shrink_to_fit();
  state.contacts.shrink_to_fit();
  state.controllers.shrink_to_fit();
  for (OwnState& c : state.controllers) c.shrink_to_fit();
  state.solver.shrink_to_fit();

  const long step = world.stepCount();
  while (!kept_.empty() && kept_.back().step >= step) {  // the timeline goes on from here
    bytes_ -= kept_.back().bytes;
    kept_.pop_back();
  }
  const size_t bytes = estimateBytes(state, world.settings());
  kept_.push_back(Kept{step, world.settings(), std::move(state), bytes});
  bytes_ += bytes;
  dropOldestOverBudget();
}

template <int D>
void WorldHistory<D>::dropOldestOverBudget() {
  while (kept_.size() > 1 && bytes_ > budget_) {
    bytes_ -= kept_.front().bytes;
    kept_.pop_front();
  }
}

template <int D>
const typename WorldHistory<D>::Kept* WorldHistory<D>::find(long step) const {
  const auto at = std::lower_bound(kept_.begin(), kept_.end(), step, [](const Kept& k, long s) { return k.step < s; });
  return at != kept_.end() && at->step == step ? &*at : nullptr;
}

template <int D>
bool WorldHistory<D>::contains(long step) const {
  return find(step) != nullptr;
}

template <int D>
void WorldHistory<D>::restore(World<D>& world, long step) const {
  const Kept* kept = find(step);
  if (!kept) {
    throw std::out_of_range("step " + std::to_string(step) + " is not kept (the history holds steps " +
                            std::to_string(oldestStep()) + " to " + std::to_string(newestStep()) + ")");
  }
  if (!world.atStepStart()) throw std::logic_error("a world can only be restored between steps");
  world.setSettings(kept->settings);  // between steps: at once (a new solver if it changed)
  world.restoreState(kept->state);
}

template <int D>
void WorldHistory<D>::setBudget(size_t budgetBytes) {
  budget_ = budgetBytes;
  dropOldestOverBudget();
}

template <int D>
void WorldHistory<D>::clear() {
  kept_.clear();
  bytes_ = 0;
}

template class WorldHistory<2>;
template class WorldHistory<3>;

}  // namespace tether
