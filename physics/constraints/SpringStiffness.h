#pragma once
// How stiff a soft row is: the spring and damper it stands for, written onto the row's
// spring fields (Row.h), which RowTargets.h turns into its softness and bias each
// substep. Either
//   hertz and damping ratio zeta, on the row's own effective mass m = 1 / K
//     (k = m omega^2, c = 2 m zeta omega, omega = 2 pi hertz: the same feel at every
//     mass, as Box2D's soft constraints), or
//   stiffness k and damping c, in SI units (N/m and N s/m along a row of metres).
// A spring and a mouse grab share it.

#include "physics/constraints/Row.h"

namespace tether {

struct SpringStiffness {
  double hertz = 0.0, dampingRatio = 0.0;  // either these
  double stiffness = 0.0, damping = 0.0;   // or these (N/m, N s/m)

  bool soft() const { return hertz > 0.0 || stiffness > 0.0; }
};

template <int D>
void setSpring(Row<D>& row, const SpringStiffness& spring) {
  row.hertz = spring.hertz;
  row.dampingRatio = spring.dampingRatio;
  row.stiffness = spring.stiffness;
  row.damping = spring.damping;
}

}  // namespace tether
