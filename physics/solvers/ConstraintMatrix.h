#pragma once
// ConstraintMatrix<D>: K = J M^-1 J^T of a substep's rows, as a sparse symmetric matrix,
//
//   K_ij = sum over the moving bodies b that rows i and j share of J_i,b M_b^-1 J_j,b^T
//          (+ gamma_i on the diagonal of a soft row: J v + b + gamma lambda = 0)
//
// K_ij is non-zero only when rows i and j act on a common moving body. Which entries
// exist (the pattern) depends only on which bodies each row joins, so it is worked out
// once and kept while the rows join the same bodies (the symbolic analysis); each solve
// then only computes the values (the numeric part).
//
// Stored as the lower triangle, column by column (CSC): column j holds its diagonal
// first, then the entries (i, j) with i > j in increasing i. For the elimination this is
// also where the graph of the rows is read: when the moving bodies and the pairs of
// bodies the rows join form a forest (chains, ropes, trees, a bridge between two pins),
// treeOrder() gives an elimination order without fill (see TreeElimination.h).

#include <span>
#include <vector>

#include "physics/constraints/Row.h"

namespace tether {

template <int D>
class ConstraintMatrix {
 public:
  // Works out the pattern again when the rows join other bodies than last time (or a
  // body became static or moving). Returns true when the pattern changed.
  bool updatePattern(std::span<const Row<D>> rows, std::span<const Body<D>> bodies);
  // The values of K for the rows as they are now (their pattern must be current).
  void assemble(std::span<const Row<D>> rows);

  int size() const { return int(columnStart_.size()) - 1; }
  // CSC arrays of the lower triangle (diagonal first in each column).
  std::span<const int> columnStart() const { return columnStart_; }
  std::span<const int> rowIndex() const { return rowIndex_; }
  std::span<const double> values() const { return values_; }

  // y = K x (the whole symmetric matrix).
  void multiply(std::span<const double> x, std::span<double> y) const;

  // An elimination order (position k -> row) in which every row is eliminated after
  // the rows beyond it in a tree of the bodies, so that eliminating it adds no entry:
  // empty when the rows' graph has a loop (two paths between two moving bodies).
  std::span<const int> treeOrder() const { return treeOrder_; }

 private:
  void findTreeOrder(std::span<const Row<D>> rows, std::span<const Body<D>> bodies);

  // The pattern's key: each row's two bodies, with -1 for a body that does not move.
  std::vector<int> rowBodies_;
  std::vector<int> columnStart_{0};
  std::vector<int> rowIndex_;
  std::vector<double> values_;
  // One term of the sum above: entry, the two rows, and on which side of each (A or B)
  // the body they share is.
  struct Coupling {
    int entry, i, j;
    bool iOnA, jOnA;
  };
  std::vector<Coupling> couplings_;
  std::vector<int> diagonal_;  // entry index of each row's diagonal
  std::vector<int> treeOrder_;
};

extern template class ConstraintMatrix<2>;
extern template class ConstraintMatrix<3>;

}  // namespace tether
