#include "physics/solvers/RowColouring.h"

#include <algorithm>
#include <bit>

namespace tether {

template <int D>
void RowColouring<D>::patternOf(std::span<const Row<D>> rows, std::vector<int>& pattern) {
  pattern.resize(2 * rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    pattern[2 * i] = rows[i].bodyA;
    pattern[2 * i + 1] = rows[i].bodyB;
  }
}

template <int D>
bool RowColouring<D>::update(std::span<const int> pattern, std::span<const Body<D>> bodies) {
  // The pattern: the bodies of every unit, and which bodies are static.
  bool same = coloured_ && std::ranges::equal(pattern_, pattern) && isStatic_.size() == bodies.size();
  for (size_t j = 0; same && j < bodies.size(); ++j) same = isStatic_[j] == char(bodies[j].isStatic());
  if (same) return false;

  isStatic_.resize(bodies.size());
  for (size_t j = 0; j < bodies.size(); ++j) isStatic_[j] = char(bodies[j].isStatic());
  pattern_.assign(pattern.begin(), pattern.end());
  const size_t units = pattern_.size() / 2;
  taken_.assign(bodies.size(), 0);
  colour_.resize(units);
  overflowCount_ = 0;
  std::uint64_t used = 0;  // the colours that hold a unit, as bits
  for (size_t i = 0; i < units; ++i) {
    // A static body does not count: its velocity never changes.
    const int a = isStatic_[size_t(pattern_[2 * i])] ? -1 : pattern_[2 * i];
    const int b = isStatic_[size_t(pattern_[2 * i + 1])] ? -1 : pattern_[2 * i + 1];
    const std::uint64_t taken = (a >= 0 ? taken_[size_t(a)] : 0) | (b >= 0 ? taken_[size_t(b)] : 0);
    // The lowest free colour (the lowest zero bit); a pinned unit under LastColours the
    // highest (the highest zero bit). maxColours when every bit is taken.
    const bool last = pinned_ == PinnedUnits::LastColours && (a < 0 || b < 0);
    const int colour = !last ? std::countr_one(taken) : taken == ~std::uint64_t(0) ? overflow : maxColours - 1 - std::countl_one(taken);
    colour_[i] = colour;
    if (colour == overflow) {
      ++overflowCount_;
      continue;
    }
    const std::uint64_t bit = std::uint64_t(1) << colour;
    if (a >= 0) taken_[size_t(a)] |= bit;
    if (b >= 0) taken_[size_t(b)] |= bit;
    used |= bit;
  }
  colourCount_ = std::popcount(used);
  // The order: a counting sort by colour, stable, so each colour keeps unit order.
  unitsBefore_.assign(size_t(overflow) + 2, 0);
  for (size_t i = 0; i < units; ++i) ++unitsBefore_[size_t(colour_[i]) + 1];
  for (size_t c = 1; c < unitsBefore_.size(); ++c) unitsBefore_[c] += unitsBefore_[c - 1];
  order_.resize(units);
  for (size_t i = 0; i < units; ++i) order_[size_t(unitsBefore_[size_t(colour_[i])]++)] = int(i);
  coloured_ = true;
  return true;
}

template class RowColouring<2>;
template class RowColouring<3>;

}  // namespace tether
