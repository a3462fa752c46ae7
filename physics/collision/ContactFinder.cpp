#include "physics/collision/ContactFinder.h"

#include <algorithm>
#include <cmath>

namespace tether {

namespace {

bool collidable(ShapeType type) { return type == ShapeType::Sphere || type == ShapeType::Box || type == ShapeType::Plane; }

// Half the size of the body's bounding box along each world axis: a box's is
// sum_j |R_kj| h_j.
template <int D>
typename Space<D>::Vec halfBounds(const Body<D>& body) {
  using Vec = typename Space<D>::Vec;
  if (body.shape.type == ShapeType::Sphere) return Vec::Constant(body.shape.radius);
  Vec half = Vec::Zero();
  for (int j = 0; j < D; ++j) half += body.arm(Vec(Vec::Unit(j) * body.shape.halfExtents[j])).cwiseAbs();
  return half;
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
    const Vec half = halfBounds(body);
    low[i] = body.position - half;
    high[i] = body.position + half;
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
