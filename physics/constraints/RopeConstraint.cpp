#include "physics/constraints/RopeConstraint.h"

#include <algorithm>

#include "physics/constraints/AnchorSeparation.h"

namespace tether {

template <int D>
RopeConstraint<D>::RopeConstraint(std::string name, int bodyA, int bodyB, Vec anchorA,
                                  Vec anchorB, double maxLength)
    : Constraint<D>(std::move(name), bodyA, bodyB),
      anchorA_(std::move(anchorA)),
      anchorB_(std::move(anchorB)),
      maxLength_(maxLength) {}

template <int D>
void RopeConstraint<D>::buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const {
  Row<D>& row = rows[0];
  this->startRow(row);
  const auto s = AnchorSeparation<D>::measure(bodies[this->bodyA()], bodies[this->bodyB()],
                                              anchorA_, anchorB_);
  row.kind = RowKind::AtMostZero;
  row.C = s.length - maxLength_;
  row.upper = 0.0;  // pull only
  s.writeJacobian(row, bodies);
}

template <int D>
void RopeConstraint<D>::evaluate(std::span<const Body<D>> bodies, double* C) const {
  const auto s = AnchorSeparation<D>::measure(bodies[this->bodyA()], bodies[this->bodyB()],
                                              anchorA_, anchorB_);
  C[0] = s.length - maxLength_;
}

template <int D>
double RopeConstraint<D>::positionError(std::span<const Body<D>> bodies) const {
  double C = 0.0;
  evaluate(bodies, &C);
  return std::max(C, 0.0);
}

template class RopeConstraint<2>;
template class RopeConstraint<3>;

}  // namespace tether
