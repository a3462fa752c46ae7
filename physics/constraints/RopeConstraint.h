#pragma once
// Rope: a maximum distance between an anchor on each body (the Worms ninja rope).
//
//   C = |pB - pA| - Lmax <= 0                 (one row, an inequality)
//   J = [-n, -(rA x n), n, (rB x n)]          the same J as the rigid rod
//   lambda <= 0                               a rope pulls, it never pushes
//
// A slack rope (C < 0) still has its row: the solver treats it speculatively (the bodies
// may close at most the slack in one step), so that a rope that snaps taut within a step
// is caught in that step, and a rope that stays slack gets lambda = 0 from the clamp.

#include <algorithm>

#include "physics/constraints/AnchorDistance.h"

namespace tether {

template <int D>
class RopeConstraint final : public AnchorDistanceConstraint<D> {
 public:
  using Vec = typename Space<D>::Vec;

  RopeConstraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB, double maxLength)
      : AnchorDistanceConstraint<D>(std::move(name), bodyA, bodyB, std::move(anchorA),
                                    std::move(anchorB), maxLength) {}

  const char* typeName() const override { return "rope"; }
  void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const override {
    if (!attached_) {  // a released rope: a row that can carry no impulse
      this->startRow(rows[0]);
      rows[0].kind = RowKind::AtMostZero;
      rows[0].lower = rows[0].upper = 0.0;
      return;
    }
    this->buildDistanceRow(bodies, rows[0]);
    rows[0].kind = RowKind::AtMostZero;
    rows[0].upper = 0.0;  // pull only
    rows[0].rate = lengthRate_;
  }
  // Only a stretched rope is in error: max(C, 0).
  double positionError(std::span<const Body<D>> bodies) const override {
    if (!attached_) return 0.0;
    double C = 0.0;
    this->evaluate(bodies, &C);
    return std::max(C, 0.0);
  }

  // A rope can be let go of (the ninja rope's release) and attached again; its row stays,
  // so the rows of the other constraints keep their places.
  bool attached() const { return attached_; }
  void setAttached(bool attached) { attached_ = attached; }

  // A rope being reeled: its length changes at this rate (m/s) through the substep, so
  // its row's target moves with it (Row::rate); the caller changes the length itself.
  double lengthRate() const { return lengthRate_; }
  void setLengthRate(double metresPerSecond) { lengthRate_ = metresPerSecond; }

  double maxLength() const { return this->length(); }
  void setMaxLength(double maxLength) { this->setLength(maxLength); }

  // What a controller changes: the anchor on A, the length, attached, the reel rate.
  void saveOwnState(std::vector<double>& out) const override {
    for (int k = 0; k < D; ++k) out.push_back(this->anchorA()[k]);
    out.insert(out.end(), {this->length(), attached_ ? 1.0 : 0.0, lengthRate_});
  }
  void restoreOwnState(std::span<const double> in) override {
    if (in.size() != size_t(D) + 3) throw std::invalid_argument("rope '" + this->name() + "': a saved state of " +
                                                                 std::to_string(D + 3) + " numbers expected");
    Vec anchor;
    for (int k = 0; k < D; ++k) anchor[k] = in[size_t(k)];
    this->setAnchorA(anchor);
    setMaxLength(in[size_t(D)]);
    attached_ = in[size_t(D) + 1] != 0.0;
    lengthRate_ = in[size_t(D) + 2];
  }

 private:
  bool attached_ = true;
  double lengthRate_ = 0.0;
};

}  // namespace tether
