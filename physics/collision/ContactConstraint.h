#pragma once
// A contact as a constraint (the tutorial's third further-work item): made when two
// shapes touch or are about to (Collide.h), kept for one step, removed when the contact
// ends. Its rows follow the same contract as every joint, so every solver, the trace
// and the solver panel treat it alike.
//
//   normal row    C = (pB - pA) . n >= 0          (n from A to B, fixed for the step)
//                 J = [-n, -(rA x n), n, (rB x n)],  lambda >= 0: a contact only pushes
//   friction rows one per tangent t (D - 1 of them), C = 0,
//                 J = [-t, -(rA x t), t, (rB x t)],  |lambda_t| <= mu lambda_n (Coulomb)
//   restitution   a normal closing faster than 0.25 m/s bounces back at e times its speed,
//                 Newton's law of restitution: by the collision pass before the solve
//                 (CollisionPass.h), or, where the pass left it closing, the row's target
//                 (RowTargets.h)
//
// pA and pB are the points found on each surface, carried with their bodies, so C is
// the separation as the bodies move through the substeps.

#include <algorithm>
#include <cmath>

#include "physics/collision/Collide.h"
#include "physics/constraints/Constraint.h"

namespace tether {

template <int D>
class ContactConstraint final : public Constraint<D> {
 public:
  using S = Space<D>;
  using Vec = typename S::Vec;
  static constexpr double bounceThreshold = 0.25;  // m/s (Box2D: 1; a cradle swings slower)

  ContactConstraint(std::string name, const ContactPoint<D>& point, const Body<D>& a, const Body<D>& b, double friction,
                    double restitution)
      : Constraint<D>(std::move(name), point.bodyA, point.bodyB, a.localPoint(point.pointA), b.localPoint(point.pointB)),
        normal_(point.normal), friction_(friction), restitution_(restitution), feature_(point.feature) {}

  // Made again from what it was made with (a restored world state, WorldState.h).
  ContactConstraint(std::string name, int bodyA, int bodyB, const Vec& anchorA, const Vec& anchorB, const Vec& normal,
                    double friction, double restitution, int feature)
      : Constraint<D>(std::move(name), bodyA, bodyB, anchorA, anchorB),
        normal_(normal), friction_(friction), restitution_(restitution), feature_(feature) {}

  // The same contact found again at the start of a step: where its point is now (its
  // warm-start impulse stays).
  void moveTo(const ContactPoint<D>& point, const Body<D>& a, const Body<D>& b, double friction, double restitution) {
    this->setAnchorA(a.localPoint(point.pointA));
    this->setAnchorB(b.localPoint(point.pointB));
    normal_ = point.normal;
    friction_ = friction;
    restitution_ = restitution;
  }

  const char* typeName() const override { return "contact"; }
  int rowCount() const override { return D; }

  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    const Body<D>& a = bodies[this->bodyA()];
    const Body<D>& b = bodies[this->bodyB()];
    const Vec armA = a.arm(this->anchorA());
    const Vec armB = b.arm(this->anchorB());
    Row<D>& normalRow = rows[0];
    this->startRow(normalRow);
    normalRow.kind = RowKind::AtLeastZero;
    normalRow.lower = 0.0;
    normalRow.C = ((b.position + armB) - (a.position + armA)).dot(normal_);
    setPointJacobian(normalRow, bodies, armA, armB, normal_);
    setBounceTarget(normalRow, bodies);
    const auto tangents = tangentsOf(normal_);
    for (int k = 1; k < D; ++k) {
      Row<D>& row = rows[k];
      this->startRow(row);
      row.kind = RowKind::Equality;
      row.frictionNormalOffset = -k;
      row.friction = friction_;
      row.lower = row.upper = 0.0;  // opened by limitFriction as the normal impulse grows
      setPointJacobian(row, bodies, armA, armB, tangents[size_t(k - 1)]);
    }
  }

  // The normal row's targets from the bodies' velocities as they are now (at the start of
  // the substep, or after the collision pass, CollisionPass.h): J v, and the bounce.
  void setBounceTarget(Row<D>& normalRow, std::span<const Body<D>> bodies) const {
    const double closing = jacobianTimesVelocity<D>(normalRow, bodies);
    normalRow.targetSpeed = closing;  // for a contact: J v as the substep starts
    normalRow.bounce = bounceSpeed(closing);
  }

  // Newton's law of restitution: closing at J v = v_n < -threshold, the bodies part at
  // e |v_n|. 0 for a contact that does not bounce (e = 0, or closing slower).
  double bounceSpeed(double closing) const {
    return restitution_ > 0.0 && closing < -bounceThreshold ? -restitution_ * closing : 0.0;
  }

  // Only overlap is an error.
  double positionError(std::span<const Body<D>> bodies) const override { return this->errorOfRows(bodies); }

  const Vec& normal() const { return normal_; }
  int feature() const { return feature_; }
  double friction() const { return friction_; }
  double restitution() const { return restitution_; }

  // D - 1 unit tangents perpendicular to n, chosen from n alone (deterministic).
  static std::array<Vec, D - 1> tangentsOf(const Vec& n) {
    if constexpr (D == 2) {
      return {Vec(-n.y(), n.x())};
    } else {
      const Vec helper = std::abs(n.x()) < 0.57735 ? Vec::UnitX() : Vec::UnitY();
      const Vec t1 = n.cross(helper).normalized();
      return {t1, n.cross(t1)};
    }
  }

 private:
  Vec normal_;
  double friction_;
  double restitution_;
  int feature_;
};

}  // namespace tether
