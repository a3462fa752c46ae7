#include "physics/collision/ContactManager.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace tether {

namespace {

template <class T>
auto keyOf(const T& p) {
  return std::tuple{p.bodyA, p.bodyB, p.feature};
}
template <int D>
auto keyOf(const ContactConstraint<D>& c) {
  return std::tuple{c.bodyA(), c.bodyB(), c.feature()};
}

}  // namespace

template <int D>
bool ContactManager<D>::update(std::span<const Body<D>> bodies, const std::unordered_set<std::uint64_t>& joinedPairs,
                               double dt) {
  finder_.find(bodies, joinedPairs, dt, points_);
  const bool had = !contacts_.empty();
  previous_.clear();
  for (size_t i = 0; i < contacts_.size(); ++i) {
    const ContactConstraint<D>& old = *contacts_[i];
    previous_.push_back({old.bodyA(), old.bodyB(), old.feature(), int(i)});
  }
  // Stable: of two contacts with one key (there should be none), the first is found.
  std::stable_sort(previous_.begin(), previous_.end(), [](const Previous& x, const Previous& y) { return keyOf(x) < keyOf(y); });
  found_.clear();
  for (const ContactPoint<D>& point : points_) {
    const Body<D>& a = bodies[size_t(point.bodyA)];
    const Body<D>& b = bodies[size_t(point.bodyB)];
    const double friction = std::sqrt(a.friction * b.friction), restitution = std::max(a.restitution, b.restitution);
    const auto match = std::lower_bound(previous_.begin(), previous_.end(), keyOf(point),
                                        [](const Previous& x, const auto& key) { return keyOf(x) < key; });
    const bool again = match != previous_.end() && keyOf(*match) == keyOf(point);
    if (again && contacts_[size_t(match->index)]) {
      // Found again: the same object, moved to the point as it is now, its impulse kept.
      std::unique_ptr<ContactConstraint<D>>& contact = contacts_[size_t(match->index)];
      contact->moveTo(point, a, b, friction, restitution);
      found_.push_back(std::move(contact));
      continue;
    }
    auto contact = std::make_unique<ContactConstraint<D>>(contactName(a.name, b.name, point.feature), point, a, b, friction,
                                                          restitution);
    if (again) {  // a second point with a key already taken: it starts from the same impulse
      for (const auto& taken : found_) {
        if (keyOf(*taken) == keyOf(point)) contact->accumulatedImpulse() = taken->accumulatedImpulse();
      }
    }
    found_.push_back(std::move(contact));
  }
  contacts_.swap(found_);
  found_.clear();  // the contacts not found again go
  return had || !contacts_.empty();
}

template <int D>
bool ContactManager<D>::clear() {
  const bool had = !contacts_.empty();
  contacts_.clear();
  return had;
}

template class ContactManager<2>;
template class ContactManager<3>;

}  // namespace tether
