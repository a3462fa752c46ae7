#pragma once
// Graph colouring of the rows, as Box2D v3 colours its constraint graph (Catto,
// "Solver2D", 2024; box2d/src/constraint_graph.c): rows of one colour share no moving
// body, so within a colour no row reads a velocity another row of that colour writes.
// Gauss-Seidel swept colour by colour is still Gauss-Seidel (each row sees every
// velocity written before it), but the rows of a colour no longer wait for each
// other: the processor overlaps them (and they could run in parallel).
//
// Greedy, in row order: each row takes the lowest colour that neither of its moving
// bodies has yet (a static body does not count: its velocity never changes). Each body
// keeps the colours it has as the bits of one word; a row whose bodies have all
// maxColours taken goes to an overflow group after the colours, whose rows may share
// bodies (Box2D's overflow constraints; swept in order, they are still Gauss-Seidel).
//
// The colouring depends only on the pattern of the rows (the moving bodies of every
// row), so it is deterministic, and kept while the pattern is unchanged: contacts that
// come or go, a body made static, colour the rows again.

#include <cstdint>
#include <span>
#include <vector>

#include "physics/constraints/Row.h"

namespace tether {

template <int D>
class RowColouring {
 public:
  static constexpr int maxColours = 64;  // bits of a body's word; overflow beyond
  static constexpr int overflow = maxColours;

  // Colours the rows again if their pattern changed since the last call (or there was
  // none); returns whether it did. No allocation once the capacities are reached.
  bool update(std::span<const Row<D>> rows, std::span<const Body<D>> bodies);

  // Every row index once, colour by colour (the overflow group last), each colour's rows
  // in row order.
  std::span<const int> order() const { return order_; }
  int colourOf(size_t row) const { return colour_[row]; }
  // Colours used, not counting the overflow group; and the rows in that group.
  int colourCount() const { return colourCount_; }
  int overflowCount() const { return overflowCount_; }

 private:
  std::vector<int> pattern_;          // per row: bodyA, bodyB
  std::vector<char> isStatic_;        // per body
  std::vector<int> colour_;           // per row
  std::vector<std::uint64_t> taken_;  // per body: the colours its rows have, as bits
  std::vector<int> order_;
  std::vector<int> rowsBefore_;       // per colour: rows in lower colours (counting sort)
  int colourCount_ = 0;
  int overflowCount_ = 0;
  bool coloured_ = false;
};

}  // namespace tether
