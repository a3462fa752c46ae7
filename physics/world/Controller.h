#pragma once
// Controller<D>: something that acts on a world at the start of each step, before the
// forces are integrated: game logic such as the ninja rope (fire, reel, wrap, release),
// a scripted timeline of actions, or a player's input. A controller may change forces,
// constraint lengths and anchors and add constraints; the step then runs as usual.

#include <span>
#include <stdexcept>
#include <vector>

namespace tether {

template <int D>
class World;

template <int D>
class Controller {
 public:
  virtual ~Controller() = default;
  virtual void beforeStep(World<D>& world) = 0;
  // At the start of every substep of length h (after beforeStep in the first): for what
  // changes continuously, such as a rope being reeled in.
  virtual void beforeSubstep(World<D>&, double /*h*/) {}

  // What the controller keeps as the world runs, for saving and restoring a world's
  // state (WorldState.h); restoreState throws std::invalid_argument for numbers that
  // saveState did not write.
  virtual void saveState(std::vector<double>& /*out*/) const {}
  // The world is the one being restored (its bodies already are): a controller may change
  // it as it did when it ran (a terrain carves its craters again).
  virtual void restoreState(World<D>& /*world*/, std::span<const double> in) {
    if (!in.empty()) throw std::invalid_argument("this controller keeps no state");
  }
};

}  // namespace tether
