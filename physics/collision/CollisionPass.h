#pragma once
// The collision pass: bouncing contacts resolved one at a time before the contact solve
// (Guendelman, Bridson and Fedkiw, "Nonconvex rigid bodies with stacking", SIGGRAPH 2003,
// section 5: a collision step of sequential impulses with restitution, then the contact
// step without it).
//
// A contact solve treats all contacts at once. Five touching balls, the first striking
// at v: the solve finds the smallest impulses that keep every pair apart and part the
// first pair at e v: the first ball bounces back at -3/5 v, the other four leave
// together at 2/5 v (momentum and energy both kept, but not a Newton's cradle). In a
// real cradle the impulse passes from ball to ball, each collision between two. Here
// each bouncing contact that closes within the substep (ContactConstraint::bounceSpeed,
// closesWithin), in a fixed order, gets the impulse of a two-body collision from the
// velocities the contacts before it left:
//
//   v_n = J v < 0,        J v -> e |v_n|:   P_n = (e |v_n| - v_n) / K   (K = J M^-1 J^T)
//   friction rows, each:  P_t = -J_t v / K_t, clamped to |P_t| <= mu P_n (Coulomb)
//
// Sweeps go forward, then backward, and so on, until no contact closes (or
// maxCollisionSweeps): the impulse runs down a row of touching balls in the sweep that
// follows the row's direction. The pass's impulses are the collisions', not the
// contacts' lambda: they are not warm-started. The solve that follows (every solver)
// sees the velocities after the collisions: the contacts the pass handled part or rest,
// and only a contact still closing (the sweeps ran out) bounces by its row's target
// (RowTargets.h). Joints play no part in the pass: the solve after it holds them.

#include <algorithm>
#include <memory>
#include <span>

#include "physics/collision/ContactConstraint.h"
#include "physics/solvers/RowTargets.h"

namespace tether {

// Enough for a row of touching balls struck from either end (one sweep runs along it,
// the next finds nothing); a heap of bouncing bodies stops there and leaves the rest to
// the rows' bounce targets.
inline constexpr int maxCollisionSweeps = 8;

// The collision pass over the step's contacts and their rows (D per contact, the normal
// row first, then the friction rows, ContactConstraint::buildRows), changing the bodies'
// velocities. Returns the number of collisions resolved (0: the velocities are as they
// were).
template <int D>
int resolveCollisions(std::span<const std::unique_ptr<ContactConstraint<D>>> contacts,
                      std::span<const Row<D>> contactRows, std::span<Body<D>> bodies, double h) {
  bool anyBounce = false;
  for (const auto& contact : contacts) anyBounce = anyBounce || contact->restitution() > 0.0;
  if (!anyBounce) return 0;
  const size_t n = contacts.size();
  int collisions = 0;
  for (int sweep = 0; sweep < maxCollisionSweeps; ++sweep) {
    const int before = collisions;
    for (size_t step = 0; step < n; ++step) {
      const size_t k = sweep % 2 == 0 ? step : n - 1 - step;
      const Row<D>* rows = contactRows.data() + k * size_t(D);
      const Row<D>& normal = rows[0];
      if (normal.effectiveMass == 0.0) continue;
      const double closing = jacobianTimesVelocity<D>(normal, bodies);
      const double bounce = contacts[k]->bounceSpeed(closing);
      if (bounce == 0.0 || !closesWithin(normal.C, closing, h)) continue;
      const double normalImpulse = normal.effectiveMass * (bounce - closing);
      applyImpulse(normal, normalImpulse, bodies);
      const double limit = contacts[k]->friction() * normalImpulse;
      for (int t = 1; t < D; ++t) {
        const Row<D>& tangent = rows[t];
        const double slip = jacobianTimesVelocity<D>(tangent, bodies);
        applyImpulse(tangent, std::clamp(-tangent.effectiveMass * slip, -limit, limit), bodies);
      }
      ++collisions;
    }
    if (collisions == before) break;
  }
  return collisions;
}

}  // namespace tether
