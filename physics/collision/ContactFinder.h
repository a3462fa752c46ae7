#pragma once
// Which bodies touch: a sort-and-sweep broad phase on bounding boxes (sorted along x,
// so the cost is O(n log n) plus the pairs that overlap in x), then the narrow phase
// (Collide.h) for each candidate pair. Planes are unbounded and tested against every
// other body.
//
// A pair is skipped when both bodies are static, when either does not collide, or when
// a constraint joins them without "collide_connected" (the pair is in joinedPairs).
// The speculative margin of a pair is 2 cm plus the distance the pair closes in one
// step at its current relative speed, so a fast body meets its contact before it
// passes through.

#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include "physics/collision/Collide.h"

namespace tether {

// The key of an unordered pair of body indices.
inline std::uint64_t bodyPairKey(int a, int b) {
  const auto lo = std::uint64_t(std::min(a, b)), hi = std::uint64_t(std::max(a, b));
  return (hi << 32) | lo;
}

template <int D>
class ContactFinder {
 public:
  static constexpr double speculativeDistance = 0.02;  // metres

  // Appends every contact point of the bodies to out (cleared first), in a
  // deterministic order: pairs by their index in the sweep, points by feature.
  void find(std::span<const Body<D>> bodies, const std::unordered_set<std::uint64_t>& joinedPairs, double dt,
            std::vector<ContactPoint<D>>& out);

 private:
  struct Entry {
    double minX, maxX;
    int body;
  };
  std::vector<Entry> sweep_;
  std::vector<int> planes_;
  std::vector<typename Space<D>::Vec> low_, high_;  // bounding boxes, by body index
};

}  // namespace tether
