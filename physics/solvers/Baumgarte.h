#pragma once
// Baumgarte stabilisation (Baumgarte 1972; the tutorial's "Adding bias"): feed a
// fraction of the position error back into the velocity target, so that drift from
// gravity and round-off is pulled back out:
//
//   J v + b = 0,   b = (beta / h) C
//
// with C reduced by the slop (an error that small is left alone), and for a limit row
// that is not violated (a slack rope, C < 0) the speculative target b = C / h: the
// bodies may close the whole gap in this substep, and no more (Catto, "Speculative
// contacts", 2013).

#include <algorithm>

#include "physics/constraints/Row.h"

namespace tether {

inline double baumgarteBias(RowKind kind, double C, double beta, double slop, double h) {
  switch (kind) {
    case RowKind::Equality: {
      const double beyondSlop = C - std::clamp(C, -slop, slop);
      return beta / h * beyondSlop;
    }
    case RowKind::AtMostZero:  // C <= 0 wanted
      return C < 0.0 ? C / h : beta / h * std::max(C - slop, 0.0);
    case RowKind::AtLeastZero:  // C >= 0 wanted
      return C > 0.0 ? C / h : beta / h * std::min(C + slop, 0.0);
    case RowKind::Motor:  // a speed target, set with the row's own (RowTargets.h)
      return 0.0;
  }
  return 0.0;
}

}  // namespace tether
