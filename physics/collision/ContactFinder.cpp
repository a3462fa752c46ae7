#include "physics/collision/ContactFinder.h"

#include <algorithm>
#include <cmath>

#include "physics/collision/SegmentChain.h"

namespace tether {

namespace {

bool collidable(ShapeType type) {
  return type == ShapeType::Sphere || type == ShapeType::Box || type == ShapeType::Plane || type == ShapeType::Chain;
}

// The body's bounding box in world axes. A box's half size along world axis k is
// sum_j |R_kj| h_j; a chain's box is its body-frame box, turned the same way about its
// centre.
template <int D>
void worldBounds(const Body<D>& body, typename Space<D>::Vec& low, typename Space<D>::Vec& high) {
  using Vec = typename Space<D>::Vec;
  Vec centre = body.position, halfSize = body.shape.halfExtents;
  if (body.shape.type == ShapeType::Sphere) halfSize = Vec::Constant(body.shape.radius);
  if constexpr (D == 2) {
    if (body.shape.type == ShapeType::Chain) {
      centre = body.worldPoint(0.5 * (body.shape.chain->low + body.shape.chain->high));
      halfSize = 0.5 * (body.shape.chain->high - body.shape.chain->low);
    }
  }
  Vec half = Vec::Zero();
  if (body.shape.type == ShapeType::Sphere) {
    half = halfSize;
  } else {
    for (int j = 0; j < D; ++j) half += body.arm(Vec(Vec::Unit(j) * halfSize[j])).cwiseAbs();
  }
  low = centre - half;
  high = centre + half;
}

}  // namespace

template <int D>
void ContactFinder<D>::find(std::span<const Body<D>> bodies, const std::unordered_set<std::uint64_t>& joinedPairs,
                            double dt, std::vector<ContactPoint<D>>& out) {
  using Vec = typename Space<D>::Vec;
  out.clear();
  sweep_.clear();
  planes_.clear();
  std::vector<Vec>& low = low_;
  std::vector<Vec>& high = high_;
  low.resize(bodies.size());
  high.resize(bodies.size());
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Body<D>& body = bodies[i];
    if (!body.collides || !collidable(body.shape.type)) continue;
    if (body.shape.type == ShapeType::Plane) {
      planes_.push_back(int(i));
      continue;
    }
    worldBounds(body, low[i], high[i]);
    sweep_.push_back({low[i].x(), high[i].x(), int(i)});
  }
  std::sort(sweep_.begin(), sweep_.end(), [](const Entry& a, const Entry& b) {
    return a.minX < b.minX || (a.minX == b.minX && a.body < b.body);
  });

  auto tryPair = [&](int ia, int ib) {
    const Body<D>& a = bodies[size_t(ia)];
    const Body<D>& b = bodies[size_t(ib)];
    if (a.isStatic() && b.isStatic()) return;
    if (joinedPairs.count(bodyPairKey(ia, ib))) return;
    const double margin = speculativeDistance + (b.linearVelocity - a.linearVelocity).norm() * dt;
    collide(a, ia, b, ib, margin, out);
  };

  // The margin can be as large as the fastest pair closes in a step; widen the sweep by
  // the largest speed so no pair that could meet is missed.
  double fastest = 0.0;
  for (const Entry& e : sweep_) fastest = std::max(fastest, bodies[size_t(e.body)].linearVelocity.norm());
  const double reach = speculativeDistance + 2.0 * fastest * dt;
  for (size_t i = 0; i < sweep_.size(); ++i) {
    for (size_t j = i + 1; j < sweep_.size() && sweep_[j].minX <= sweep_[i].maxX + reach; ++j) {
      const int ia = sweep_[i].body, ib = sweep_[j].body;
      bool overlap = true;
      for (int k = 1; k < D; ++k) {
        overlap = overlap && low[size_t(ib)][k] <= high[size_t(ia)][k] + reach && low[size_t(ia)][k] <= high[size_t(ib)][k] + reach;
      }
      if (overlap) tryPair(std::min(ia, ib), std::max(ia, ib));
    }
  }
  for (int plane : planes_) {
    for (const Entry& e : sweep_) tryPair(plane, e.body);
  }
}

template class ContactFinder<2>;
template class ContactFinder<3>;

}  // namespace tether
