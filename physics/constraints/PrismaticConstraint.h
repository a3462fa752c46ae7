#pragma once
// Prismatic joint (slider): B slides along an axis fixed in A and does not turn
// relative to A; optional limits and a linear motor along the axis (a lift).
//
//   with d = pB - pA, the axis a = RA axisA and perpendiculars n_k = RA normalA_k:
//   slide rows   C_k = d . n_k = 0,  J_k = [-n_k, -((d + rA) x n_k), n_k, (rB x n_k)]
//                (the (d + rA) arm: n_k turns with A, Box2D's b2PrismaticJoint)   (D - 1)
//   orientation  the weld's angular rows (JointRows.h)                             (1 or 3)
//   limits       x = d . a:  x - lower >= 0,  x - upper <= 0, J along a
//   motor        J v = d/dt x -> speed, |lambda| <= max force * h

#include "physics/constraints/Constraint.h"
#include "physics/constraints/JointRows.h"

namespace tether {

template <int D>
class PrismaticConstraint final : public Constraint<D> {
 public:
  using S = Space<D>;
  using Vec = typename S::Vec;

  PrismaticConstraint(std::string name, std::span<const Body<D>> bodies, int bodyA, int bodyB, Vec anchorA,
                      Vec anchorB, const Vec& axisA, AxisDrive<D> drive)
      : Constraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA), std::move(anchorB)),
        rest_(restRotation(bodies[size_t(bodyA)].rotation, bodies[size_t(bodyB)].rotation)),
        axisA_(axisA.normalized()),
        drive_(drive) {
    if constexpr (D == 2) {
      normalsA_[0] = Vec(-axisA_.y(), axisA_.x());
    } else {
      normalsA_[0] = axisA_.unitOrthogonal();
      normalsA_[1] = axisA_.cross(normalsA_[0]);
    }
  }

  const char* typeName() const override { return "prismatic"; }
  int rowCount() const override { return D - 1 + S::angularDimension + drive_.rowCount(); }

  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    Row<D> blank;
    this->startRow(blank);
    const Body<D>& a = bodies[size_t(this->bodyA())];
    const Body<D>& b = bodies[size_t(this->bodyB())];
    const Vec armA = a.arm(this->anchorA());
    const Vec armB = b.arm(this->anchorB());
    const Vec d = (b.position + armB) - (a.position + armA);
    int k = 0;
    for (; k < D - 1; ++k) {
      const Vec n = a.arm(normalsA_[size_t(k)]);
      rows[k] = blank;
      rows[k].C = d.dot(n);
      setPointJacobian(rows[k], bodies, Vec(d + armA), armB, n);
    }
    writeOrientationRows(bodies, blank, rest_, rows + k);
    k += S::angularDimension;
    const Vec axis = a.arm(axisA_);
    Row<D> axisRow = blank;
    setPointJacobian(axisRow, bodies, Vec(d + armA), armB, axis);
    drive_.writeRows(axisRow, d.dot(axis), rows + k);
  }
  double positionError(std::span<const Body<D>> bodies) const override { return this->errorOfRows(bodies); }

  // x: how far B's anchor is from A's along the axis.
  double translation(std::span<const Body<D>> bodies) const {
    const Body<D>& a = bodies[size_t(this->bodyA())];
    const Body<D>& b = bodies[size_t(this->bodyB())];
    return (b.worldPoint(this->anchorB()) - a.worldPoint(this->anchorA())).dot(a.arm(axisA_));
  }
  AxisDrive<D>& drive() { return drive_; }

 private:
  typename S::Rotation rest_;
  Vec axisA_;
  std::array<Vec, D - 1> normalsA_;
  AxisDrive<D> drive_;
};

}  // namespace tether
