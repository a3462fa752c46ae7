#include "physics/constraints/HingeConstraint.h"

namespace tether {

template <int D>
HingeConstraint<D>::HingeConstraint(std::string name, std::span<const Body<D>> bodies, int bodyA, int bodyB,
                                    Vec anchorA, Vec anchorB, const Vec& axisA, AxisDrive<D> drive)
    : Constraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB)),
      rest_(restRotation(bodies[size_t(bodyA)].rotation, bodies[size_t(bodyB)].rotation)),
      axisA_(axisA.normalized()),
      drive_(drive) {
  if constexpr (D == 3) {
    const Body<D>& a = bodies[size_t(bodyA)];
    const Body<D>& b = bodies[size_t(bodyB)];
    axisB_ = b.rotation.conjugate() * (a.rotation * axisA_);
    normalB1_ = axisB_.unitOrthogonal();
    normalB2_ = axisB_.cross(normalB1_);
  } else {
    axisB_ = normalB1_ = normalB2_ = axisA_;
  }
}

template <int D>
typename Space<D>::Angular HingeConstraint<D>::worldAxis(const Body<D>& a) const {
  if constexpr (D == 2) return 1.0;
  else return a.arm(axisA_);
}

template <int D>
double HingeConstraint<D>::angle(std::span<const Body<D>> bodies) const {
  const Body<D>& a = bodies[size_t(this->bodyA())];
  const Body<D>& b = bodies[size_t(this->bodyB())];
  const auto turn = relativeRotation(a.rotation, b.rotation, rest_);
  if constexpr (D == 2) return turn;
  else return angleAbout(turn, axisA_);
}

template <int D>
double HingeConstraint<D>::axisError(std::span<const Body<D>> bodies) const {
  if constexpr (D == 2) {
    return 0.0;
  } else {
    const Vec a = bodies[size_t(this->bodyA())].arm(axisA_);
    const Vec b = bodies[size_t(this->bodyB())].arm(axisB_);
    return std::atan2(a.cross(b).norm(), a.dot(b));
  }
}

template <int D>
double HingeConstraint<D>::angularSpeed(std::span<const Body<D>> bodies) const {
  const Body<D>& a = bodies[size_t(this->bodyA())];
  const Body<D>& b = bodies[size_t(this->bodyB())];
  return S::dot(worldAxis(a), b.angularVelocity - a.angularVelocity);
}

template <int D>
void HingeConstraint<D>::buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const {
  Row<D> blank;
  this->startRow(blank);
  writePointRows(bodies, blank, this->anchorA(), this->anchorB(), rows);
  int k = D;
  const Body<D>& a = bodies[size_t(this->bodyA())];
  if constexpr (D == 3) {
    const Body<D>& b = bodies[size_t(this->bodyB())];
    const Vec axis = a.arm(axisA_);
    for (const Vec& normal : {normalB1_, normalB2_}) {
      const Vec u = b.arm(normal);
      rows[k] = blank;
      rows[k].C = axis.dot(u);
      setAngularJacobian(rows[k], bodies, Vec(u.cross(axis)));
      ++k;
    }
  }
  Row<D> axisRow = blank;
  setAngularJacobian(axisRow, bodies, worldAxis(a));
  drive_.writeRows(axisRow, angle(bodies), rows + k);
}

template class HingeConstraint<2>;
template class HingeConstraint<3>;

}  // namespace tether
