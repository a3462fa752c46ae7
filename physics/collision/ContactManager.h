#pragma once
// ContactManager<D>: the contacts of the current step (contacts as constraints).
//
// At the start of every step (the world's find_contacts phase) collision detection
// (ContactFinder) finds the points where bodies touch or are about to; each point found
// again (the same two bodies and feature) keeps the contact object it had, with its
// name and the impulse it ended the last step with (warm starting), moved to where the
// point is now; a new point gets a new contact, a point no longer found loses its own.
// A contact's name ("contact A/B", "#feature" for the second and later points of a
// pair) is made once, when it first appears, never per step.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

#include "physics/collision/ContactConstraint.h"
#include "physics/collision/ContactFinder.h"

namespace tether {

template <int D>
class ContactManager {
 public:
  using Contacts = std::vector<std::unique_ptr<ContactConstraint<D>>>;

  // Finds the step's contacts. Returns true when there were or are any (the world lays
  // out its rows again).
  bool update(std::span<const Body<D>> bodies, const std::unordered_set<std::uint64_t>& joinedPairs, double dt);
  // No contacts (collision detection off). Returns true when there were some.
  bool clear();

  std::span<const std::unique_ptr<ContactConstraint<D>>> contacts() const { return contacts_; }
  // For restoring a saved state: the contacts as they were saved.
  void restore(Contacts contacts) { contacts_ = std::move(contacts); }

  // "contact A/B" (#feature for the second and later points of a pair): the name a
  // contact has in the trace and the solver panel.
  static std::string contactName(const std::string& a, const std::string& b, int feature) {
    return "contact " + a + "/" + b + (feature ? "#" + std::to_string(feature) : "");
  }

 private:
  ContactFinder<D> finder_;
  std::vector<ContactPoint<D>> points_;
  Contacts contacts_, found_;
  // The last step's contacts by (bodyA, bodyB, feature), for finding them again.
  struct Previous {
    int bodyA, bodyB, feature, index;
  };
  std::vector<Previous> previous_;
};

extern template class ContactManager<2>;
extern template class ContactManager<3>;

}  // namespace tether
