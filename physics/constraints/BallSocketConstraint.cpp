#include "physics/constraints/BallSocketConstraint.h"

#include "physics/constraints/JointRows.h"

namespace tether {

template <int D>
BallSocketConstraint<D>::BallSocketConstraint(std::string name, int bodyA, int bodyB,
                                              Vec anchorA, Vec anchorB)
    : Constraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB)) {}

template <int D>
void BallSocketConstraint<D>::buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const {
  Row<D> blank;
  this->startRow(blank);
  writePointRows(bodies, blank, this->anchorA(), this->anchorB(), rows);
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
