#include "physics/solvers/ExactRowSolve.h"

#include <algorithm>
#include <cmath>

namespace tether {

namespace {

// J_i M^-1 J_j^T over the body the two rows share (the body's blocks of each row).
template <int D>
double coupling(const Row<D>& i, const Row<D>& j, int body) {
  using S = Space<D>;
  double sum = 0.0;
  if (i.bodyA == body) {
    if (j.bodyA == body) sum += i.linearA.dot(j.velocityPerImpulseA) + S::dot(i.angularA, j.angularVelocityPerImpulseA);
    if (j.bodyB == body) sum += i.linearA.dot(j.velocityPerImpulseB) + S::dot(i.angularA, j.angularVelocityPerImpulseB);
  }
  if (i.bodyB == body) {
    if (j.bodyA == body) sum += i.linearB.dot(j.velocityPerImpulseA) + S::dot(i.angularB, j.angularVelocityPerImpulseA);
    if (j.bodyB == body) sum += i.linearB.dot(j.velocityPerImpulseB) + S::dot(i.angularB, j.angularVelocityPerImpulseB);
  }
  return sum;
}

}  // namespace

template <int D>
void ExactRowSolve<D>::assemble(std::span<const Row<D>> rows, std::span<const Body<D>> bodies) {
  rowsOfBody_.resize(bodies.size());
  for (auto& list : rowsOfBody_) list.clear();
  for (size_t r = 0; r < rows.size(); ++r) {
    for (int body : {rows[r].bodyA, rows[r].bodyB}) {
      if (!bodies[size_t(body)].isStatic()) rowsOfBody_[size_t(body)].push_back(int(r));
    }
  }
  triplets_.clear();
  for (size_t b = 0; b < rowsOfBody_.size(); ++b) {
    for (int i : rowsOfBody_[b]) {
      for (int j : rowsOfBody_[b]) {
        triplets_.emplace_back(i, j, coupling(rows[size_t(i)], rows[size_t(j)], int(b)));
      }
    }
  }
  // A soft row (spring): J v + b + gamma lambda = 0 puts gamma on K's diagonal.
  // Friction rows get a touch of it too (1e-6 of their own K): two contact points of the
  // same pair of bodies have friction rows with the same J, a K with no unique answer,
  // and the regularised solve shares the friction equally instead of picking opposite
  // extremes at the cone.
  for (size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].softness != 0.0) triplets_.emplace_back(int(r), int(r), rows[r].softness);
    if (rows[r].frictionNormalOffset != 0 && rows[r].effectiveMass > 0.0) {
      triplets_.emplace_back(int(r), int(r), 1e-6 / rows[r].effectiveMass);
    }
  }
  K_.resize(Eigen::Index(rows.size()), Eigen::Index(rows.size()));
  K_.setFromTriplets(triplets_.begin(), triplets_.end());  // duplicates (two shared bodies) are summed
}

template <int D>
bool ExactRowSolve<D>::solve(std::span<const Row<D>> rows, std::span<const Body<D>> bodies, std::vector<double>& lambda) {
  const Eigen::Index n = Eigen::Index(rows.size());
  lambda.resize(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) lambda[r] = rows[r].lambda;
  if (n == 0) return true;
  assemble(rows, bodies);

  // r = J v + b for every row, from the velocities as they are now.
  Eigen::VectorXd residual(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    residual[r] = rowVelocityError(rows[size_t(r)], jacobianTimesVelocity<D>(rows[size_t(r)], bodies));
  }
  // Friction's bounds depend on the normal impulses (|lambda_t| <= mu lambda_n): each
  // pass solves with the bounds fixed from the last pass's normal impulses (the first
  // from the impulses the rows start with), until the normal impulses settle.
  std::vector<double> lower(rows.size()), upper(rows.size());
  bool hasFriction = false;
  for (size_t r = 0; r < rows.size(); ++r) {
    lower[r] = rows[r].lower;
    upper[r] = rows[r].upper;
    hasFriction = hasFriction || rows[r].frictionNormalOffset != 0;
  }
  std::vector<double> normalBefore;
  for (int pass = 0; pass < (hasFriction ? 4 : 1); ++pass) {
    for (size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].frictionNormalOffset == 0) continue;
      const double limit = rows[r].friction * std::max(lambda[size_t(std::ptrdiff_t(r) + rows[r].frictionNormalOffset)], 0.0);
      lower[r] = -limit;
      upper[r] = limit;
    }
    normalBefore = lambda;
    for (size_t r = 0; r < rows.size(); ++r) lambda[r] = rows[r].lambda;
    if (!solveWithBounds(rows, residual, lower, upper, lambda)) return false;
    double change = 0.0, size = 1e-300;
    for (size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].kind != RowKind::AtLeastZero) continue;
      change = std::max(change, std::abs(lambda[r] - normalBefore[r]));
      size = std::max(size, std::abs(lambda[r]));
    }
    if (change <= 1e-9 * size) break;
  }
  return true;
}

// The box-bounded problem: find delta with lower <= lambda0 + delta <= upper and, for
// each row, K delta + r = 0 where lambda is inside its bounds, or the sign that holds it
// at the bound. An active set: free rows are solved, fixed rows sit at a bound.
template <int D>
bool ExactRowSolve<D>::solveWithBounds(std::span<const Row<D>> rows, const Eigen::VectorXd& residual,
                                       const std::vector<double>& lower, const std::vector<double>& upper,
                                       std::vector<double>& lambda) {
  const Eigen::Index n = Eigen::Index(rows.size());
  // A limit that is not violated (a slack rope, a joint inside its limits, a contact not
  // yet touching) starts fixed at lambda = 0: it joins only if the velocities would
  // break it, which also keeps it from making K singular beside a motor or another
  // limit with the same J. So does a friction row with no normal impulse to lean on.
  std::vector<char> fixed(rows.size(), 0);
  for (size_t r = 0; r < rows.size(); ++r) {
    const Row<D>& row = rows[r];
    if ((row.kind == RowKind::AtLeastZero && row.C >= 0.0) || (row.kind == RowKind::AtMostZero && row.C <= 0.0) ||
        lower[r] == upper[r]) {
      fixed[r] = 1;
      lambda[r] = std::clamp(0.0, lower[r], upper[r]);
    }
  }
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  for (int round = 0; round <= 2 * int(n) + 2; ++round) {
    // K_FF delta_F = -(r_F + K_FB delta_B): the fixed rows enter as known impulses,
    // and each fixed row is an identity row of the system.
    Eigen::SparseMatrix<double> system = K_;
    Eigen::VectorXd rhs = -residual;
    for (Eigen::Index c = 0; c < n; ++c) {
      if (!fixed[size_t(c)]) continue;
      const double bound = (lambda[size_t(c)] - rows[size_t(c)].lambda);  // delta of the fixed row
      for (Eigen::SparseMatrix<double>::InnerIterator it(K_, c); it; ++it) rhs[it.row()] -= it.value() * bound;
    }
    for (Eigen::Index k = 0; k < system.outerSize(); ++k) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(system, k); it; ++it) {
        if (fixed[size_t(it.row())] || fixed[size_t(it.col())]) it.valueRef() = it.row() == it.col() ? 1.0 : 0.0;
      }
    }
    for (Eigen::Index c = 0; c < n; ++c) {
      if (fixed[size_t(c)]) rhs[c] = lambda[size_t(c)] - rows[size_t(c)].lambda;
      // A row with no moving body has an empty column: pin it where it is.
      if (system.coeff(c, c) == 0.0) {
        system.coeffRef(c, c) = 1.0;
        rhs[c] = 0.0;
      }
    }
    if (!factor_) factor_ = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
    factor_->compute(system);
    if (factor_->info() != Eigen::Success) return false;
    // A (nearly) zero pivot: K is singular, the rows are redundant (for example a
    // straight chain pushed along its own line between fixed ends), and an exact
    // answer does not exist. Say so rather than return an enormous one.
    const Eigen::VectorXd pivots = factor_->vectorD().cwiseAbs();
    if (pivots.minCoeff() <= 1e-8 * std::max(pivots.maxCoeff(), 1e-300)) return false;
    delta = factor_->solve(rhs);

    bool changed = false;
    const Eigen::VectorXd after = residual + K_ * delta;  // J v + b once every delta is applied
    for (size_t r = 0; r < rows.size(); ++r) {
      const double value = rows[r].lambda + delta[Eigen::Index(r)];
      if (!fixed[r]) {
        if (value > upper[r] || value < lower[r]) {
          fixed[r] = 1;
          lambda[r] = std::clamp(value, lower[r], upper[r]);
          changed = true;
        } else {
          lambda[r] = value;
        }
      } else if (lower[r] < upper[r]) {
        // At the upper bound the row wants more (J v + b < 0); at the lower, less. Free it
        // when the velocity says otherwise.
        const bool atUpper = lambda[r] >= upper[r];
        if ((atUpper && after[Eigen::Index(r)] > 1e-12) || (!atUpper && after[Eigen::Index(r)] < -1e-12)) {
          fixed[r] = 0;
          changed = true;
        }
      }
    }
    if (!changed) return true;
  }
  return true;
}

template class ExactRowSolve<2>;
template class ExactRowSolve<3>;

}  // namespace tether
