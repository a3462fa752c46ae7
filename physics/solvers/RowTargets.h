#pragma once
// Rows whose velocity target is set by the constraint, not by the solver's
// stabilisation: applied after every solver's prepare(), so that a motor, a spring and
// a bouncing contact mean the same thing under every solver.
//
//   Forces    bounds given as a force or torque (Row::boundsAreForces: a motor's
//             maximum torque, a grab's maximum force) become the impulse of one
//             substep: lower h, upper h, so |lambda| / h never exceeds the force
//   Motor     J v -> target speed:                 b = -targetSpeed
//   Spring    soft row (Catto, "Soft Constraints", GDC 2011; Box2D v3 b2MakeSoft), the
//             implicit Euler step of a spring k and damper c on the row:
//             gamma = 1 / (h (c + h k)),  b = k C / (c + h k),  effective mass 1 / (K + gamma)
//             with k, c given, or from hertz and damping ratio zeta on the row's effective
//             mass m = 1 / K: k = m omega^2, c = 2 m zeta omega (omega = 2 pi hertz), which
//             is Box2D's gamma = K / a2, b = (omega / a1) C, a1 = 2 zeta + h omega, a2 = h omega a1
//   Rate      a target that moves (a rope reeling in: L changes at dL/dt = rate):
//             dC/dt = J v - rate, so b -= rate under every stabilisation
//   Bounce    a contact closing at speed v_n > threshold: J v -> e |v_n| (Newton's
//             restitution law), b = min(b, -bounce) so a deep contact still pushes out
//             (only contacts the collision pass, CollisionPass.h, left closing: those it
//             handled already part)

#include <algorithm>
#include <numbers>
#include <span>

#include "physics/constraints/Row.h"

namespace tether {

// A soft row's spring k (N/m) and damper c (N s/m): given, or from its hertz and damping
// ratio on the row's (rigid) effective mass m, k = m omega^2, c = 2 m zeta omega.
// k = 0 for a row that is not soft.
struct SpringCoefficients {
  double k = 0.0, c = 0.0;
};

template <int D>
SpringCoefficients springOf(const Row<D>& row) {
  if (row.stiffness > 0.0) return {row.stiffness, row.damping};
  if (row.hertz > 0.0) {
    const double omega = 2.0 * std::numbers::pi * row.hertz;
    return {row.effectiveMass * omega * omega, 2.0 * row.effectiveMass * row.dampingRatio * omega};
  }
  return {};
}

// A contact at separation C closing at J v (< 0) touches within the substep h: it bounces
// in this substep, not before it touches.
inline bool closesWithin(double C, double jv, double h) { return C + jv * h <= 0.0; }

template <int D>
void applyRowTargets(std::span<Row<D>> rows, double h) {
  for (Row<D>& row : rows) {
    row.bias -= row.rate;
    if (row.boundsAreForces) {  // the impulse of one substep
      row.lower *= h;
      row.upper *= h;
    }
    if (row.kind == RowKind::Motor) {
      row.bias = -row.targetSpeed;
      row.keepsBias = true;
    } else if (const SpringCoefficients spring = springOf(row); spring.k > 0.0 && row.effectiveMass > 0.0) {
      const double K = 1.0 / row.effectiveMass;
      const double k = spring.k, c = spring.c;
      row.softness = 1.0 / (h * (c + h * k));
      row.bias = k * row.C / (c + h * k);
      row.effectiveMass = 1.0 / (K + row.softness);
      row.keepsBias = true;
    } else if (row.bounce > 0.0 && closesWithin(row.C, row.targetSpeed, h)) {
      row.bias = std::min(row.bias, -row.bounce);
      row.keepsBias = true;
    }
  }
}

}  // namespace tether
