#pragma once
// Constraint<D>: the base of every constraint type. A constraint joins two bodies and
// turns their current poses into rows (see Row.h); it never applies impulses itself.
//
// Each constraint can also evaluate C for any poses of its bodies, so that position-level
// solvers and tests (the Jacobian against a finite difference of C) use the same C.

#include <array>
#include <cmath>
#include <span>
#include <string>

#include "physics/constraints/Row.h"

namespace tether {

template <int D>
class Constraint {
 public:
  using Vec = typename Space<D>::Vec;
  static constexpr int maxRows = 8;

  // anchorA, anchorB: the points the constraint acts at, in each body's own frame.
  Constraint(std::string name, int bodyA, int bodyB, Vec anchorA, Vec anchorB)
      : name_(std::move(name)), bodyA_(bodyA), bodyB_(bodyB), anchorA_(std::move(anchorA)),
        anchorB_(std::move(anchorB)) {}
  virtual ~Constraint() = default;

  virtual const char* typeName() const = 0;
  virtual int rowCount() const = 0;

  // Writes rowCount() rows for the bodies' current poses: bodies, J, C, kind, bounds and
  // effective mass. Bias and lambda are the solver's business.
  virtual void buildRows(std::span<const Body<D>> bodies, Row<D>* rows) const = 0;

  // C of each row (rowCount() values) for the bodies' current poses.
  virtual void evaluate(std::span<const Body<D>> bodies, double* C) const = 0;

  // The error reported to users: the Euclidean norm of C over the rows. A limit (rope)
  // overrides this to count only its violation.
  virtual double positionError(std::span<const Body<D>> bodies) const {
    std::array<double, maxRows> C{};
    evaluate(bodies, C.data());
    double sum = 0.0;
    for (int i = 0; i < rowCount(); ++i) sum += C[i] * C[i];
    return std::sqrt(sum);
  }

  const std::string& name() const { return name_; }
  int bodyA() const { return bodyA_; }
  int bodyB() const { return bodyB_; }
  const Vec& anchorA() const { return anchorA_; }
  const Vec& anchorB() const { return anchorB_; }

  // lambda of each row at the end of the last substep, for warm starting the next one.
  std::array<double, maxRows>& accumulatedImpulse() { return accumulatedImpulse_; }
  const std::array<double, maxRows>& accumulatedImpulse() const { return accumulatedImpulse_; }
  // Sum of lambda over the substeps of the last whole step: the impulse it applied.
  std::array<double, maxRows>& lastStepImpulse() { return lastStepImpulse_; }
  const std::array<double, maxRows>& lastStepImpulse() const { return lastStepImpulse_; }

 protected:
  // Fills the part of a row every constraint shares.
  void startRow(Row<D>& row) const {
    row = Row<D>{};
    row.bodyA = bodyA_;
    row.bodyB = bodyB_;
  }

 private:
  std::string name_;
  int bodyA_;
  int bodyB_;
  Vec anchorA_;
  Vec anchorB_;
  std::array<double, maxRows> accumulatedImpulse_{};
  std::array<double, maxRows> lastStepImpulse_{};
};

}  // namespace tether
