#pragma once
// Graph colouring of the rows, as Box2D v3 colours its constraint graph (Catto,
// "Solver2D", 2024; box2d/src/constraint_graph.c, b2AssignJointColor): rows of one
// colour share no moving body, so within a colour no row reads a velocity another row
// of that colour writes. Gauss-Seidel swept colour by colour is still Gauss-Seidel (each
// row sees every velocity written before it), but the rows of a colour no longer wait
// for each other: the processor overlaps them (and they could run in parallel).
//
// What is coloured is a list of units, each joining two bodies: Gauss-Seidel's rows, or
// soft step's blocks (a joint's rows solved together, RowBlocks.h).
//
// Greedy, in unit order: a unit takes the lowest colour that neither of its moving
// bodies has yet (a static body does not count: its velocity never changes). With
// PinnedUnits::LastColours, Box2D's two ranges: a unit with one moving body (a pin to
// the ground, a contact with a static floor) takes the highest colour that body has
// not, so it is swept after the moving pairs and has the last word (Box2D: "higher
// priority than dyn-dyn constraints"). Soft step colours its joints so, and then sweeps
// as Box2D v3 does. Gauss-Seidel keeps the lowest colour for every row: on the bridges
// tried (P4, the crate bridge, the SI rope bridge) neither rule converged further at
// every effort. Each body keeps the colours it has as the bits of one word; a unit whose
// bodies have all maxColours taken goes to an overflow group after the colours, whose
// units may share bodies (Box2D's overflow constraints; swept in order, they are still
// Gauss-Seidel).
//
// The colouring depends only on the pattern (the two bodies of every unit, and which
// bodies are static), so it is deterministic, and kept while the pattern is unchanged:
// contacts that come or go, a body made static, colour the units again.

#include <cstdint>
#include <span>
#include <vector>

#include "physics/constraints/Row.h"

namespace tether {

// Where a unit with one moving body goes: the lowest free colour, as every unit, or
// the highest (after the units between two moving bodies), as Box2D v3.
enum class PinnedUnits { LowestColour, LastColours };

template <int D>
class RowColouring {
 public:
  explicit RowColouring(PinnedUnits pinned = PinnedUnits::LowestColour) : pinned_(pinned) {}

  static constexpr int maxColours = 64;  // bits of a body's word; overflow beyond
  static constexpr int overflow = maxColours;

  // Colours the units again if the pattern changed since the last call (or there was
  // none); returns whether it did. pattern holds each unit's two bodies (bodyA, bodyB,
  // then the next unit's). No allocation once the capacities are reached.
  bool update(std::span<const int> pattern, std::span<const Body<D>> bodies);
  // The pattern of rows, one unit each: each row's bodyA and bodyB.
  static void patternOf(std::span<const Row<D>> rows, std::vector<int>& pattern);

  // Every unit's index once, colour by colour (the overflow group last), each colour's
  // units in unit order.
  std::span<const int> order() const { return order_; }
  int colourOf(size_t unit) const { return colour_[unit]; }
  // Colours that hold a unit, not counting the overflow group; and the units in that group.
  int colourCount() const { return colourCount_; }
  int overflowCount() const { return overflowCount_; }

 private:
  std::vector<int> pattern_;          // per unit: bodyA, bodyB
  std::vector<char> isStatic_;        // per body
  std::vector<int> colour_;           // per unit
  std::vector<std::uint64_t> taken_;  // per body: the colours its units have, as bits
  std::vector<int> order_;
  std::vector<int> unitsBefore_;      // per colour: units in lower colours (counting sort)
  int colourCount_ = 0;
  int overflowCount_ = 0;
  bool coloured_ = false;
  PinnedUnits pinned_;
};

}  // namespace tether
