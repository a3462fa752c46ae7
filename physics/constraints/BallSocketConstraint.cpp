#include "physics/constraints/BallSocketConstraint.h"

namespace tether {

template <int D>
BallSocketConstraint<D>::BallSocketConstraint(std::string name, int bodyA, int bodyB,
                                              Vec anchorA, Vec anchorB)
    : Constraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB)) {}

template <int D>
void BallSocketConstraint<D>::buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const {
  const Body<D>& a = bodies[this->bodyA()];
  const Body<D>& b = bodies[this->bodyB()];
  const Vec armA = a.arm(this->anchorA());
  const Vec armB = b.arm(this->anchorB());
  const Vec separation = (b.position + armB) - (a.position + armA);
  for (int k = 0; k < D; ++k) {
    Row<D>& row = rows[k];
    this->startRow(row);
    row.kind = RowKind::Equality;
    row.C = separation[k];
    setPointJacobian(row, bodies, armA, armB, Vec(Vec::Unit(k)));
  }
}

template <int D>
void BallSocketConstraint<D>::evaluate(std::span<const Body<D>> bodies, double* C) const {
  const Body<D>& a = bodies[this->bodyA()];
  const Body<D>& b = bodies[this->bodyB()];
  const Vec separation = b.worldPoint(this->anchorB()) - a.worldPoint(this->anchorA());
  for (int k = 0; k < D; ++k) C[k] = separation[k];
}

template class BallSocketConstraint<2>;
template class BallSocketConstraint<3>;

}  // namespace tether
