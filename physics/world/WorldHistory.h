#pragma once
// WorldHistory<D>: the recent steps of a world, so a student steps back, scrubs a
// timeline and replays from any kept step, bit-identically to the original run.
//
// It keeps, per step, the world's whole state (WorldState.h: poses, velocities, every
// impulse for warm starting, the contacts, what constraints, controllers and the solver
// keep of their own) and the settings it ran with: restore(world, k) puts both back, and
// the world then steps on exactly as it did from step k. The states live in a ring: the
// newest are kept, as many as fit in a memory budget (256 MB by default), each state's
// size estimated from what it holds, so a 10,000-link chain keeps fewer steps than a
// pendulum.
//
// It is plain physics (no GL, no UI, no files), in physics/world beside the state it
// keeps, so the window, the Python module and the tests use the same one.
//
// One timeline: recording a step at or before the newest kept one (after a restore, or
// a restart) replaces that step and drops the ones after it, as the run now goes on from
// there. A grab is not part of a state (Constraint::userInput): a restore lets go of it.

#include <cstddef>
#include <deque>

#include "physics/world/World.h"

namespace tether {

template <int D>
class WorldHistory {
 public:
  static constexpr size_t defaultBudgetBytes = size_t(256) << 20;

  explicit WorldHistory(size_t budgetBytes = defaultBudgetBytes) : budget_(budgetBytes) {}

  // Keeps the world as it is now (between steps: throws std::logic_error inside one),
  // under its step number (World::stepCount). Drops the oldest steps until the rest fit
  // in the budget; the newest step is kept even when it alone is larger.
  void record(const World<D>& world);
  // Puts the world back to a kept step, its settings too (throws std::out_of_range when
  // the step is not kept, std::logic_error inside a step). To replay under other settings,
  // change them after the restore; a new solver then starts from its own fresh state.
  void restore(World<D>& world, long step) const;

  bool contains(long step) const;
  bool empty() const { return kept_.empty(); }
  size_t size() const { return kept_.size(); }
  long oldestStep() const { return kept_.empty() ? -1 : kept_.front().step; }  // -1: none
  long newestStep() const { return kept_.empty() ? -1 : kept_.back().step; }
  // The kept steps' estimated memory, and the budget they are kept within.
  size_t bytes() const { return bytes_; }
  size_t budget() const { return budget_; }
  void setBudget(size_t budgetBytes);
  void clear();

  // What a kept step holds in memory: the state's numbers and the settings' text.
  static size_t estimateBytes(const WorldState<D>& state, const WorldSettings<D>& settings);

 private:
  struct Kept {
    long step;
    WorldSettings<D> settings;
    WorldState<D> state;
    size_t bytes;
  };
  const Kept* find(long step) const;
  void dropOldestOverBudget();

  std::deque<Kept> kept_;  // oldest first, step numbers increasing
  size_t bytes_ = 0;
  size_t budget_;
};

extern template class WorldHistory<2>;
extern template class WorldHistory<3>;

}  // namespace tether
