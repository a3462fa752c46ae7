#include "physics/constraints/DistanceConstraint.h"

#include "physics/constraints/AnchorSeparation.h"

namespace tether {

template <int D>
DistanceConstraint<D>::DistanceConstraint(std::string name, int bodyA, int bodyB, Vec anchorA,
                                          Vec anchorB, double length)
    : Constraint<D>(std::move(name), bodyA, bodyB),
      anchorA_(std::move(anchorA)),
      anchorB_(std::move(anchorB)),
      length_(length) {}

template <int D>
void DistanceConstraint<D>::buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const {
  Row<D>& row = rows[0];
  this->startRow(row);
  const auto s = AnchorSeparation<D>::measure(bodies[this->bodyA()], bodies[this->bodyB()],
                                              anchorA_, anchorB_);
  row.kind = RowKind::Equality;
  row.C = s.length - length_;
  s.writeJacobian(row, bodies);
}

template <int D>
void DistanceConstraint<D>::evaluate(std::span<const Body<D>> bodies, double* C) const {
  const auto s = AnchorSeparation<D>::measure(bodies[this->bodyA()], bodies[this->bodyB()],
                                              anchorA_, anchorB_);
  C[0] = s.length - length_;
}

template class DistanceConstraint<2>;
template class DistanceConstraint<3>;

}  // namespace tether
