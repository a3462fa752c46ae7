#include "physics/solvers/ExactRowSolve.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tether {

// The pattern (and the analysis of the factorisation that will use it) when the rows
// join other bodies than last time, then K's values for these rows.
template <int D>
void ExactRowSolve<D>::prepareMatrix(std::span<const Row<D>> rows, std::span<const Body<D>> bodies) {
  if (K_.updatePattern(rows, bodies) || !analysed_) {
    const size_t n = rows.size();
    if (useTree()) {
      tree_.analyse(K_.columnStart(), K_.rowIndex(), K_.treeOrder());
    } else {
      // The sparse path's matrix has the same pattern (lower triangle, CSC).
      sparseK_.resize(Eigen::Index(n), Eigen::Index(n));
      std::vector<Eigen::Triplet<double>> pattern;
      pattern.reserve(K_.rowIndex().size());
      for (size_t j = 0; j < n; ++j) {
        for (int e = K_.columnStart()[j]; e < K_.columnStart()[j + 1]; ++e) pattern.emplace_back(K_.rowIndex()[size_t(e)], int(j), 1.0);
      }
      sparseK_.setFromTriplets(pattern.begin(), pattern.end());
      sparseK_.makeCompressed();
      if (!sparse_) sparse_ = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
      sparse_->analyzePattern(sparseK_);
    }
    for (auto* v : {&residual_, &lower_, &upper_, &start_, &rhs_, &delta_, &fixedDelta_, &product_}) v->resize(n);
    fixed_.resize(n);
    system_.resize(K_.values().size());
    sparseRhs_.resize(Eigen::Index(n));
    sparseSolution_.resize(Eigen::Index(n));
    analysed_ = true;
  }
  K_.assemble(rows);
}

template <int D>
bool ExactRowSolve<D>::solve(std::span<const Row<D>> rows, std::span<const Body<D>> bodies, std::vector<double>& lambda) {
  const size_t n = rows.size();
  lambda.resize(n);
  for (size_t r = 0; r < n; ++r) lambda[r] = rows[r].lambda;
  if (n == 0) return true;
  prepareMatrix(rows, bodies);

  // r = J v + b for every row, from the velocities as they are now.
  bool hasFriction = false;
  for (size_t r = 0; r < n; ++r) {
    residual_[r] = rowVelocityError(rows[r], jacobianTimesVelocity<D>(rows[r], bodies));
    lower_[r] = rows[r].lower;
    upper_[r] = rows[r].upper;
    start_[r] = rows[r].lambda;
    hasFriction = hasFriction || rows[r].frictionNormalOffset != 0;
  }
  // Friction's bounds depend on the normal impulses (|lambda_t| <= mu lambda_n): each
  // pass solves with the bounds fixed from the last pass's normal impulses (the first
  // from the impulses the rows start with), until the normal impulses settle.
  for (int pass = 0; pass < (hasFriction ? 4 : 1); ++pass) {
    for (size_t r = 0; r < n; ++r) {
      if (rows[r].frictionNormalOffset == 0) continue;
      const double limit = rows[r].friction * std::max(lambda[size_t(std::ptrdiff_t(r) + rows[r].frictionNormalOffset)], 0.0);
      lower_[r] = -limit;
      upper_[r] = limit;
    }
    normalBefore_ = lambda;
    for (size_t r = 0; r < n; ++r) lambda[r] = rows[r].lambda;
    if (!solveWithBounds(rows, start_, lambda)) return false;
    if (!hasFriction) break;
    double change = 0.0, size = 1e-300;
    for (size_t r = 0; r < n; ++r) {
      if (rows[r].kind != RowKind::AtLeastZero) continue;
      change = std::max(change, std::abs(lambda[r] - normalBefore_[r]));
      size = std::max(size, std::abs(lambda[r]));
    }
    if (change <= 1e-9 * size) break;
  }
  return true;
}

template <int D>
bool ExactRowSolve<D>::solvePositions(std::span<const Row<D>> rows, std::span<const Body<D>> bodies,
                                      std::vector<double>& delta) {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  const size_t n = rows.size();
  delta.assign(n, 0.0);
  if (n == 0) return true;
  prepareMatrix(rows, bodies);
  for (size_t r = 0; r < n; ++r) {
    const Row<D>& row = rows[r];
    start_[r] = 0.0;
    residual_[r] = row.C;
    lower_[r] = row.kind == RowKind::AtLeastZero ? 0.0 : -infinity;
    upper_[r] = row.kind == RowKind::AtMostZero ? 0.0 : infinity;
    // Motors, springs and friction have no position error to remove.
    if (setsItsOwnTarget(row) || row.frictionNormalOffset != 0) lower_[r] = upper_[r] = residual_[r] = 0.0;
  }
  return solveWithBounds(rows, start_, delta);
}

// Factors the system the active set leaves (in system_), by the tree or the sparse LDL^T.
template <int D>
bool ExactRowSolve<D>::factor() {
  if (useTree()) return tree_.factor(system_);
  std::copy(system_.begin(), system_.end(), sparseK_.valuePtr());
  sparse_->factorize(sparseK_);
  if (sparse_->info() != Eigen::Success) return false;
  // A (nearly) zero pivot: K is singular, the rows are redundant (for example a
  // straight chain pushed along its own line between fixed ends), and an exact
  // answer does not exist. Say so rather than return an enormous one.
  const Eigen::VectorXd pivots = sparse_->vectorD().cwiseAbs();
  return pivots.minCoeff() > 1e-8 * std::max(pivots.maxCoeff(), 1e-300);
}

template <int D>
void ExactRowSolve<D>::solveFactored(std::span<const double> b, std::span<double> x) {
  if (useTree()) {
    tree_.solve(b, x);
    return;
  }
  for (size_t r = 0; r < b.size(); ++r) sparseRhs_[Eigen::Index(r)] = b[r];
  sparseSolution_ = sparse_->solve(sparseRhs_);
  for (size_t r = 0; r < x.size(); ++r) x[r] = sparseSolution_[Eigen::Index(r)];
}

// The box-bounded problem: find delta with lower <= start + delta <= upper and, for
// each row, K delta + r = 0 where lambda is inside its bounds, or the sign that holds it
// at the bound. An active set: free rows are solved, fixed rows sit at a bound.
template <int D>
bool ExactRowSolve<D>::solveWithBounds(std::span<const Row<D>> rows, std::span<const double> start,
                                       std::vector<double>& lambda) {
  const size_t n = rows.size();
  const std::span<const int> columnStart = K_.columnStart(), rowIndex = K_.rowIndex();
  const std::span<const double> K = K_.values();
  // A limit that is not violated (a slack rope, a joint inside its limits, a contact not
  // yet touching) starts fixed at lambda = 0: it joins only if the velocities would
  // break it, which also keeps it from making K singular beside a motor or another
  // limit with the same J. So does a friction row with no normal impulse to lean on.
  for (size_t r = 0; r < n; ++r) {
    const Row<D>& row = rows[r];
    fixed_[r] = (row.kind == RowKind::AtLeastZero && row.C >= 0.0) || (row.kind == RowKind::AtMostZero && row.C <= 0.0) ||
                lower_[r] == upper_[r];
    if (fixed_[r]) lambda[r] = std::clamp(0.0, lower_[r], upper_[r]);
  }
  for (int round = 0; round <= 2 * int(n) + 2; ++round) {
    // K_FF delta_F = -(r_F + K_FB delta_B): the fixed rows enter as known impulses,
    // and each fixed row is an identity row of the system.
    bool anyFixed = false, anyReleasable = false;
    for (size_t r = 0; r < n; ++r) {
      fixedDelta_[r] = fixed_[r] ? lambda[r] - start[r] : 0.0;
      anyFixed = anyFixed || fixed_[r];
      anyReleasable = anyReleasable || (fixed_[r] && lower_[r] < upper_[r]);
    }
    if (anyFixed) {
      K_.multiply(fixedDelta_, product_);
      for (size_t r = 0; r < n; ++r) rhs_[r] = -residual_[r] - product_[r];
    } else {
      for (size_t r = 0; r < n; ++r) rhs_[r] = -residual_[r];
    }
    if (!anyFixed) std::copy(K.begin(), K.end(), system_.begin());
    for (size_t j = 0; j < n; ++j) {
      if (anyFixed) {
        for (int e = columnStart[j]; e < columnStart[j + 1]; ++e) {
          const size_t i = size_t(rowIndex[size_t(e)]);
          system_[size_t(e)] = fixed_[i] || fixed_[j] ? (i == j ? 1.0 : 0.0) : K[size_t(e)];
        }
      }
      if (fixed_[j]) rhs_[j] = fixedDelta_[j];
      // A row with no moving body has an empty column: pin it where it is.
      if (system_[size_t(columnStart[j])] == 0.0) {
        system_[size_t(columnStart[j])] = 1.0;
        rhs_[j] = 0.0;
      }
    }
    if (!factor()) return false;
    solveFactored(rhs_, delta_);

    bool changed = false;
    // J v + b once every delta is applied, residual + K delta: only a fixed row that may
    // be freed asks for it.
    if (anyReleasable) K_.multiply(delta_, product_);
    for (size_t r = 0; r < n; ++r) {
      const double value = start[r] + delta_[r];
      const double after = anyReleasable ? residual_[r] + product_[r] : 0.0;
      if (!fixed_[r]) {
        if (value > upper_[r] || value < lower_[r]) {
          fixed_[r] = 1;
          lambda[r] = std::clamp(value, lower_[r], upper_[r]);
          changed = true;
        } else {
          lambda[r] = value;
        }
      } else if (lower_[r] < upper_[r]) {
        // At the upper bound the row wants more (J v + b < 0); at the lower, less. Free it
        // when the velocity says otherwise.
        const bool atUpper = lambda[r] >= upper_[r];
        if ((atUpper && after > 1e-12) || (!atUpper && after < -1e-12)) {
          fixed_[r] = 0;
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
