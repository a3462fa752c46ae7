#include "physics/solvers/RowColouring.h"

#include <bit>

namespace tether {

template <int D>
bool RowColouring<D>::update(std::span<const Row<D>> rows, std::span<const Body<D>> bodies) {
  // The pattern: the bodies of every row, and which bodies are static (compared body by
  // body, then row by row: two streams through memory).
  bool same = coloured_ && pattern_.size() == 2 * rows.size() && isStatic_.size() == bodies.size();
  for (size_t j = 0; same && j < bodies.size(); ++j) same = isStatic_[j] == char(bodies[j].isStatic());
  for (size_t i = 0; same && i < rows.size(); ++i) {
    same = pattern_[2 * i] == rows[i].bodyA && pattern_[2 * i + 1] == rows[i].bodyB;
  }
  if (same) return false;

  isStatic_.resize(bodies.size());
  for (size_t j = 0; j < bodies.size(); ++j) isStatic_[j] = char(bodies[j].isStatic());
  pattern_.resize(2 * rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    pattern_[2 * i] = rows[i].bodyA;
    pattern_[2 * i + 1] = rows[i].bodyB;
  }
  // Greedy: the lowest colour neither moving body has taken (the lowest zero bit of the
  // union of their words).
  taken_.assign(bodies.size(), 0);
  colour_.resize(rows.size());
  colourCount_ = overflowCount_ = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    // A static body does not count: its velocity never changes.
    const int a = isStatic_[size_t(pattern_[2 * i])] ? -1 : pattern_[2 * i];
    const int b = isStatic_[size_t(pattern_[2 * i + 1])] ? -1 : pattern_[2 * i + 1];
    const std::uint64_t used = (a >= 0 ? taken_[size_t(a)] : 0) | (b >= 0 ? taken_[size_t(b)] : 0);
    const int colour = std::countr_one(used);  // maxColours when every bit is taken
    colour_[i] = colour;
    if (colour == overflow) {
      ++overflowCount_;
      continue;
    }
    const std::uint64_t bit = std::uint64_t(1) << colour;
    if (a >= 0) taken_[size_t(a)] |= bit;
    if (b >= 0) taken_[size_t(b)] |= bit;
    if (colour + 1 > colourCount_) colourCount_ = colour + 1;
  }
  // The order: a counting sort by colour, stable, so each colour keeps row order.
  rowsBefore_.assign(size_t(overflow) + 2, 0);
  for (size_t i = 0; i < rows.size(); ++i) ++rowsBefore_[size_t(colour_[i]) + 1];
  for (size_t c = 1; c < rowsBefore_.size(); ++c) rowsBefore_[c] += rowsBefore_[c - 1];
  order_.resize(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) order_[size_t(rowsBefore_[size_t(colour_[i])]++)] = int(i);
  coloured_ = true;
  return true;
}

template class RowColouring<2>;
template class RowColouring<3>;

}  // namespace tether
