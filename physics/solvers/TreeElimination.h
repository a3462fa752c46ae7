#pragma once
// TreeElimination: K = L D L^T for the rows of a constraint graph without loops, in
// time linear in the number of rows (Baraff, "Linear-time dynamics using Lagrange
// multipliers", SIGGRAPH 1996).
//
// The elimination order comes from ConstraintMatrix::treeOrder(): every row after the
// rows beyond it in the tree of bodies. Eliminating row k (right-looking, on the
// permuted matrix A = P K P^T):
//
//   d_k   = A_kk
//   L_ik  = A_ik / d_k                       for the rows i > k sharing a body with k
//   A_ij -= L_ik d_k L_jk                    for every pair i >= j of those rows
//
// and in that order the pairs (i, j) are always entries A already has: no fill, so L
// has the pattern of K and the work per row is bounded by the rows on one body. Which
// entries each elimination updates is worked out once per pattern (analyse), so a
// factorisation is three flat loops over precomputed indices (factor), and a solve
// L y = b, D z = y, L^T x = z two more (solve).
//
// analyse() also accepts orders that do fill (it adds the entries); fill() says how
// many, and is 0 for a tree order.

#include <span>
#include <vector>

namespace tether {

class TreeElimination {
 public:
  // The pattern of K's lower triangle in CSC (diagonal first in each column: see
  // ConstraintMatrix), and the elimination order (position k -> row).
  void analyse(std::span<const int> columnStart, std::span<const int> rowIndex, std::span<const int> order);
  // Factors the matrix with these values (in the pattern given to analyse). Returns false
  // when a pivot is (nearly) zero: K is singular, the rows redundant.
  bool factor(std::span<const double> values);
  // x = K^-1 b, both by row (b and x may be the same span).
  void solve(std::span<const double> b, std::span<double> x);

  int fill() const { return fill_; }
  int size() const { return int(order_.size()); }

 private:
  std::vector<int> order_;         // position -> row
  std::vector<int> entryStart_;    // L's columns (by position): diagonal, then entries
  std::vector<int> entryPosition_; // position (row of L) of each entry
  std::vector<double> L_;          // values: D on the diagonals, L below
  std::vector<int> source_;        // for each of K's entries, its place in L_
  // Eliminating k updates, for each pair p <= q of its entries (in that order), the entry
  // updateTarget_[u] of L_: A_ij -= A_ik L_jk (A_ik = d_k L_ik, before scaling).
  std::vector<int> updateTarget_;
  std::vector<double> work_;
  int fill_ = 0;
};

}  // namespace tether
