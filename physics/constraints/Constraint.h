#pragma once
// Constraint<D>: the base of every constraint type. A constraint joins two bodies and
// turns their current poses into rows (see Row.h); it never applies impulses itself.
//
// Each constraint can also evaluate C for any poses of its bodies, so that position-level
// solvers and tests (the Jacobian against a finite difference of C) use the same C.

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/constraints/BreakLimit.h"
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

  // C of each row (rowCount() values) for the bodies' current poses. By default the C
  // of the rows buildRows writes; a constraint may compute it more cheaply.
  virtual void evaluate(std::span<const Body<D>> bodies, double* C) const {
    std::array<Row<D>, maxRows> rows;
    buildRows(bodies, rows.data());
    for (int i = 0; i < rowCount(); ++i) C[i] = rows[size_t(i)].C;
  }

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
  // Between steps only (a rope wrapping round a corner moves its anchor).
  void setAnchorA(const Vec& anchor) { anchorA_ = anchor; }
  void setAnchorB(const Vec& anchor) { anchorB_ = anchor; }

  // What the constraint changes in itself as a world runs (a rope reeled or moved by a
  // controller), for saving and restoring a world's state (WorldState.h): appended to
  // `out`, and read back from exactly what was appended. Most constraints change nothing.
  virtual void saveOwnState(std::vector<double>& /*out*/) const {}
  // Throws std::invalid_argument when `in` is not what saveOwnState wrote.
  virtual void restoreOwnState(std::span<const double> in) {
    if (!in.empty()) throw std::invalid_argument("constraint '" + name_ + "' keeps no state of its own");
  }

  // Bodies joined by a constraint do not collide with each other, unless it says so.
  bool collideConnected() const { return collideConnected_; }
  void setCollideConnected(bool collide) { collideConnected_ = collide; }

  // A constraint that stands for the user's hand (a mouse grab, Grab.h), made and unmade
  // as the user acts: not part of a world's saved state (WorldState.h), and a restored
  // state has none (World::restoreState removes it, as the state was saved without it).
  bool userInput() const { return userInput_; }
  void setUserInput(bool userInput) { userInput_ = userInput; }

  // A breakable constraint (BreakLimit.h): once the force or torque it carried over a
  // step passed its limit, it is broken and has no rows in a world's solve from the
  // next step on (rowsInSolve() is 0); it still has rowCount() rows of its own (impulses,
  // saved state), all zero.
  const BreakLimit& breakLimit() const { return breakLimit_; }
  void setBreakLimit(const BreakLimit& limit) { breakLimit_ = limit; }
  bool broken() const { return broken_; }
  void setBroken(bool broken) { broken_ = broken; }
  int rowsInSolve() const { return broken_ ? 0 : rowCount(); }

  // lambda of each row at the end of the last substep, for warm starting the next one.
  std::array<double, maxRows>& accumulatedImpulse() { return accumulatedImpulse_; }
  const std::array<double, maxRows>& accumulatedImpulse() const { return accumulatedImpulse_; }
  // Sum of lambda over the substeps of the last whole step: the impulse it applied.
  std::array<double, maxRows>& lastStepImpulse() { return lastStepImpulse_; }
  const std::array<double, maxRows>& lastStepImpulse() const { return lastStepImpulse_; }

 protected:
  // The error of a constraint with limit, motor or friction rows: the norm of C over its
  // equality rows and its violated limits (a limit that holds, a motor and friction
  // have no error).
  double errorOfRows(std::span<const Body<D>> bodies) const {
    std::array<Row<D>, maxRows> rows;
    buildRows(bodies, rows.data());
    double sum = 0.0;
    for (int i = 0; i < rowCount(); ++i) {
      const Row<D>& row = rows[size_t(i)];
      double C = row.C;
      if (row.kind == RowKind::AtMostZero) C = std::max(C, 0.0);
      if (row.kind == RowKind::AtLeastZero) C = std::min(C, 0.0);
      if (row.kind == RowKind::Motor || row.frictionNormalOffset != 0) C = 0.0;
      sum += C * C;
    }
    return std::sqrt(sum);
  }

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
  bool collideConnected_ = false;
  bool userInput_ = false;
  BreakLimit breakLimit_;
  bool broken_ = false;
  std::array<double, maxRows> accumulatedImpulse_{};
  std::array<double, maxRows> lastStepImpulse_{};
};

}  // namespace tether
