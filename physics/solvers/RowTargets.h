#pragma once
// Rows whose velocity target is set by the constraint, not by the solver's
// stabilisation: applied after every solver's prepare(), so that a motor, a spring and
// a bouncing contact mean the same thing under every solver.
//
//   Motor     J v -> target speed:                 b = -targetSpeed
//             the row's bounds arrive as max force or torque and become impulses, times h
//   Spring    soft row (Catto, "Soft Constraints", GDC 2011; Box2D v3 b2MakeSoft):
//             with omega = 2 pi hertz, zeta the damping ratio and K the row's mass,
//             a1 = 2 zeta + h omega,  a2 = h omega a1
//             gamma = K / a2,  b = (omega / a1) C,  effective mass = 1 / (K + gamma)
//             which is the implicit Euler step of a spring k = m omega^2 with damper
//             c = 2 m zeta omega on the row's effective mass m = 1 / K; given k and c
//             directly instead: gamma = 1 / (h (c + h k)), b = k C / (c + h k)
//   Rate      a target that moves (a rope reeling in: L changes at dL/dt = rate):
//             dC/dt = J v - rate, so b -= rate under every stabilisation
//   Bounce    a contact closing at speed v_n > threshold: J v -> e |v_n| (Newton's
//             restitution law), b = min(b, -bounce) so a deep contact still pushes out

#include <algorithm>
#include <span>

#include "physics/constraints/Row.h"

namespace tether {

template <int D>
void applyRowTargets(std::span<Row<D>> rows, double h) {
  constexpr double twoPi = 6.28318530717958647692;
  for (Row<D>& row : rows) {
    row.bias -= row.rate;
    if (row.kind == RowKind::Motor) {
      row.bias = -row.targetSpeed;
      row.lower *= h;  // the bounds came as force or torque: the impulse of one substep
      row.upper *= h;
      row.keepsBias = true;
    } else if (row.hertz > 0.0 && row.effectiveMass > 0.0) {
      const double K = 1.0 / row.effectiveMass;
      const double omega = twoPi * row.hertz;
      const double a1 = 2.0 * row.dampingRatio + h * omega;
      const double a2 = h * omega * a1;
      row.softness = K / a2;
      row.bias = omega / a1 * row.C;
      row.effectiveMass = 1.0 / (K + row.softness);
      row.keepsBias = true;
    } else if (row.stiffness > 0.0 && row.effectiveMass > 0.0) {
      const double K = 1.0 / row.effectiveMass;
      const double k = row.stiffness, c = row.damping;
      row.softness = 1.0 / (h * (c + h * k));
      row.bias = k * row.C / (c + h * k);
      row.effectiveMass = 1.0 / (K + row.softness);
      row.keepsBias = true;
    } else if (row.bounce > 0.0 && row.C + row.targetSpeed * h <= 0.0) {  // closes this substep
      row.bias = std::min(row.bias, -row.bounce);
      row.keepsBias = true;
    }
  }
}

}  // namespace tether
