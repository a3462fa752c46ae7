#pragma once
// RowBlocks<D>: the equality rows of one joint, solved together (block Gauss-Seidel).
//
// A ball-and-socket's D rows join the same two bodies, so each row's impulse changes the
// other rows' J v. Solved one row at a time, a soft row is softened by its own K_ii;
// solved as a block, the joint's n rows (2 or 3 for a ball-and-socket, up to 6 for a
// weld) see their whole n x n matrix K = J M^-1 J^T:
//
//   K_kl = sum over the two bodies b of J_k,b M_b^-1 J_l,b^T          (rowCoupling, Row.h)
//   delta lambda = -K^-1 (J v + b)                                     (the block's rows at once)
//
// For a soft joint (SoftStepSolver.h) this decides how far the joint stretches under a
// load F: at rest the soft update is zero, which leaves C = K F / omega^2. With the
// block's K that is the stretch along the force. Row by row it is K_ii F_i / omega^2 for
// each world axis: a plank pulled along its own axis has K = 2/m along it (a plank's
// turning does not move its end along the plank), but the x and y rows each count the
// turning as well (K_ii up to 8/m), and the joint stretches about twice as far.
// Box2D v3 solves its point joints as a 2 x 2 block (b2Solve22 in revolute_joint.c).
//
// Which rows make a block: a constraint's consecutive rows that are plain equalities
// (no bounds, no friction, no target of their own, the same two bodies). Contacts,
// ropes, limits, motors and springs stay single rows, as does a joint whose K is
// singular (a row no body can move along).

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "physics/constraints/Constraint.h"
#include "physics/constraints/Row.h"

namespace tether {

struct RowBlock {
  int first = 0;       // index of the block's first row
  int count = 1;       // rows in the block (1: a single row, solved on its own)
  int inverse = -1;    // offset of K^-1 (count x count, row-major) in the store; -1 for a single row
};

template <int D>
class RowBlocks {
 public:
  static constexpr int maxRows = 6;

  // Groups rows (owned by owners, in row order: each owner has rowCount() of them) and
  // factors each block's K for the rows as they are now. Without owners (or when they
  // do not own exactly these rows) every row is a block of its own.
  void build(std::span<const Row<D>> rows, std::span<const Constraint<D>* const> owners) {
    blocks_.clear();
    inverses_.clear();
    size_t owned = 0;
    for (const Constraint<D>* owner : owners) owned += size_t(owner->rowCount());
    if (owners.empty() || owned != rows.size()) {
      for (size_t i = 0; i < rows.size(); ++i) blocks_.push_back({int(i), 1, -1});
      return;
    }
    int first = 0;
    for (const Constraint<D>* owner : owners) {
      const int end = first + owner->rowCount();
      int i = first;
      while (i < end) {
        int n = 1;
        if (solvedTogether(rows[size_t(i)])) {
          while (i + n < end && n < maxRows && solvedTogether(rows[size_t(i + n)]) && sameBodies(rows[size_t(i)], rows[size_t(i + n)])) ++n;
        }
        if (n == 1 || !addBlock(rows, i, n)) {
          for (int k = 0; k < n; ++k) blocks_.push_back({i + k, 1, -1});
        }
        i += n;
      }
      first = end;
    }
  }

  std::span<const RowBlock> blocks() const { return blocks_; }
  const double* inverse(const RowBlock& block) const { return inverses_.data() + block.inverse; }

  // inverse = K^-1 for a symmetric positive definite n x n K (row-major); false when a
  // pivot is below 1e-12 of K's largest diagonal entry (K singular: a row no body moves
  // along, or two rows that are the same). 2 x 2 and 3 x 3 (every ball-and-socket, a 2D
  // weld) by the adjugate, larger ones (a 3D hinge or weld) by Eigen's LDL^T.
  static bool invert(const double* K, int n, double* inverse) {
    double largest = 0.0;
    for (int k = 0; k < n; ++k) largest = std::max(largest, K[k * n + k]);
    const double tiny = 1e-12 * largest;
    if (n == 2) {
      const double a = K[0], b = K[1], d = K[3];
      const double det = a * d - b * b;
      if (!(a > tiny && det > tiny * a)) return false;
      inverse[0] = d / det;
      inverse[1] = inverse[2] = -b / det;
      inverse[3] = a / det;
      return true;
    }
    if (n == 3) {
      const double a = K[0], b = K[1], c = K[2], e = K[4], f = K[5], i = K[8];
      const double A = e * i - f * f, B = c * f - b * i, C = b * f - c * e;  // cofactors of the first row
      const double det = a * A + b * B + c * C;
      const double minor2 = a * e - b * b;  // leading minors: positive for positive definite
      if (!(a > tiny && minor2 > tiny * a && det > tiny * minor2)) return false;
      const double entries[9] = {A, B, C, B, a * i - c * c, b * c - a * f, C, b * c - a * f, minor2};
      for (int k = 0; k < 9; ++k) inverse[k] = entries[k] / det;
      return true;
    }
    using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, maxRows, maxRows>;
    const Eigen::Map<const Matrix> map(K, n, n);
    const Eigen::LDLT<Matrix> ldlt(map);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > tiny)) return false;
    Eigen::Map<Matrix>(inverse, n, n) = ldlt.solve(Matrix::Identity(n, n));
    return true;
  }

 private:
  static bool solvedTogether(const Row<D>& row) {
    return row.kind == RowKind::Equality && !setsItsOwnTarget(row) && !row.keepsBias && row.frictionNormalOffset == 0 &&
           row.softness == 0.0 && row.effectiveMass > 0.0 && std::isinf(row.lower) && std::isinf(row.upper);
  }
  static bool sameBodies(const Row<D>& a, const Row<D>& b) { return a.bodyA == b.bodyA && a.bodyB == b.bodyB; }

  // K of rows first .. first + n - 1 and its inverse; false (no block) when K is singular.
  bool addBlock(std::span<const Row<D>> rows, int first, int n) {
    double K[maxRows * maxRows];
    for (int k = 0; k < n; ++k) {
      for (int l = k; l < n; ++l) {
        const Row<D>& a = rows[size_t(first + k)];
        const Row<D>& b = rows[size_t(first + l)];
        K[k * n + l] = K[l * n + k] = rowCoupling<D>(a, true, b, true) + rowCoupling<D>(a, false, b, false);
      }
    }
    const size_t offset = inverses_.size();
    inverses_.resize(offset + size_t(n * n));
    if (!invert(K, n, inverses_.data() + offset)) {
      inverses_.resize(offset);
      return false;
    }
    blocks_.push_back({first, n, int(offset)});
    return true;
  }

  std::vector<RowBlock> blocks_;
  std::vector<double> inverses_;
};

}  // namespace tether
