#pragma once
// SweepOrder<D>: the order in which a sweeping solver visits its units (Gauss-Seidel's
// rows, soft step's blocks) in a substep, from the settings' `order`:
//
//   forward   as the scene lists them (an empty order)
//   reverse   the other way round
//   shuffled  a new permutation every substep (Fisher-Yates) from a generator seeded by
//             the settings' `seed`, so runs repeat exactly; its state is saved with the
//             world's (saveState), so a resumed run draws the same permutations
//   colour    colour by colour of a graph colouring (RowColouring.h): units of a colour
//             share no moving body, as Box2D v3 sweeps its constraint graph (the units
//             with one moving body at the lowest free colour or last, as the solver asks)
//
// Every order converges to the same answer; how fast depends on it.

#include <random>
#include <span>
#include <vector>

#include "physics/solvers/RowColouring.h"
#include "physics/solvers/SolverSettings.h"

namespace tether {

template <int D>
class SweepOrder {
 public:
  // pinned: where the colour order puts units with one moving body (RowColouring.h).
  explicit SweepOrder(PinnedUnits pinned) : colouring_(pinned) {}

  // This substep's order of `count` units. fillPattern(std::vector<int>&) writes each
  // unit's two bodies (bodyA, bodyB per unit); it is called for the colour order only.
  template <class FillPattern>
  void update(const SolverSettings& settings, size_t count, std::span<const Body<D>> bodies, FillPattern&& fillPattern) {
    if (settings.order == RowOrder::Colour) {  // coloured again only when the pattern changes
      fillPattern(pattern_);
      colouring_.update(std::span<const int>(pattern_), bodies);
      order_.assign(colouring_.order().begin(), colouring_.order().end());
    } else {
      arrange(settings, count);
    }
  }

  // Unit indices in sweep order; empty for forward (unit k is the k-th).
  const std::vector<int>& order() const { return order_; }
  size_t unitAt(size_t k) const { return order_.empty() ? k : size_t(order_[k]); }

  // The shuffled order's generator: whether seeded, the seed, the Mersenne twister's words.
  bool seeded() const { return seeded_; }
  void forgetShuffle() { seeded_ = false; }  // the next shuffled substep seeds afresh
  void saveState(std::vector<double>& out) const;
  void restoreState(std::span<const double> in, const char* solverName);

 private:
  void arrange(const SolverSettings& settings, size_t count);  // forward, reverse, shuffled

  std::vector<int> order_;  // empty: forward
  std::mt19937 shuffle_{1};
  unsigned seed_ = 0;
  bool seeded_ = false;
  RowColouring<D> colouring_;
  std::vector<int> pattern_;  // the colour order's: each unit's two bodies
};

}  // namespace tether
