#include "physics/solvers/TreeElimination.h"

#include <algorithm>
#include <cmath>

namespace tether {

void TreeElimination::analyse(std::span<const int> columnStart, std::span<const int> rowIndex,
                              std::span<const int> order) {
  const size_t n = order.size();
  order_.assign(order.begin(), order.end());
  std::vector<int> position(n);
  for (size_t k = 0; k < n; ++k) position[size_t(order[k])] = int(k);
  // The entries below the diagonal of each column of A = P K P^T.
  std::vector<std::vector<int>> below(n);
  int original = 0;
  for (size_t j = 0; j < n; ++j) {
    for (int e = columnStart[j] + 1; e < columnStart[j + 1]; ++e) {
      const int a = position[j], b = position[size_t(rowIndex[size_t(e)])];
      below[size_t(std::min(a, b))].push_back(std::max(a, b));
      ++original;
    }
  }
  // Symbolic elimination: eliminating k makes every pair of its later neighbours
  // neighbours (an entry that was not there is fill).
  entryStart_.assign(1, 0);
  entryPosition_.clear();
  updateTarget_.clear();
  int entries = 0;
  for (size_t k = 0; k < n; ++k) {
    std::vector<int>& list = below[k];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    entryPosition_.push_back(int(k));
    entryPosition_.insert(entryPosition_.end(), list.begin(), list.end());
    entryStart_.push_back(int(entryPosition_.size()));
    entries += int(list.size());
    for (size_t p = 0; p < list.size(); ++p) {
      for (size_t q = p + 1; q < list.size(); ++q) below[size_t(list[p])].push_back(list[q]);
    }
  }
  fill_ = entries - original;
  // Where each update lands, now that every column's entries are known.
  auto entryOf = [&](int row, int column) {
    const auto first = entryPosition_.begin() + entryStart_[size_t(column)];
    if (row == column) return int(first - entryPosition_.begin());
    const auto last = entryPosition_.begin() + entryStart_[size_t(column) + 1];
    return int(std::lower_bound(first + 1, last, row) - entryPosition_.begin());
  };
  for (size_t k = 0; k < n; ++k) {
    const int first = entryStart_[k] + 1, last = entryStart_[k + 1];
    for (int p = first; p < last; ++p) {
      for (int q = p; q < last; ++q) {
        // A_ij -= L_ik d_k L_jk with i = position of q >= j = position of p.
        updateTarget_.push_back(entryOf(entryPosition_[size_t(q)], entryPosition_[size_t(p)]));
      }
    }
  }
  // Where each of K's entries goes in L.
  source_.resize(rowIndex.size());
  for (size_t j = 0; j < n; ++j) {
    for (int e = columnStart[j]; e < columnStart[j + 1]; ++e) {
      const int a = position[j], b = position[size_t(rowIndex[size_t(e)])];
      source_[size_t(e)] = entryOf(std::max(a, b), std::min(a, b));
    }
  }
  L_.assign(entryPosition_.size(), 0.0);
  work_.assign(n, 0.0);
}

bool TreeElimination::factor(std::span<const double> values) {
  if (fill_ > 0) std::fill(L_.begin(), L_.end(), 0.0);  // entries K does not have
  for (size_t e = 0; e < values.size(); ++e) L_[size_t(source_[e])] = values[e];
  const size_t n = order_.size();
  double smallest = INFINITY, largest = 0.0;
  size_t u = 0;
  for (size_t k = 0; k < n; ++k) {
    const double d = L_[size_t(entryStart_[k])];
    smallest = std::min(smallest, std::abs(d));
    largest = std::max(largest, std::abs(d));
    if (d == 0.0) return false;
    const double inverse = 1.0 / d;
    const int first = entryStart_[k] + 1, last = entryStart_[k + 1];
    for (int e = first; e < last; ++e) L_[size_t(e)] *= inverse;
    for (int p = first; p < last; ++p) {
      const double Apk = L_[size_t(p)] * d;
      for (int q = p; q < last; ++q) L_[size_t(updateTarget_[size_t(u++)])] -= Apk * L_[size_t(q)];
    }
  }
  // A (nearly) zero pivot: the rows are redundant and there is no unique answer.
  return n == 0 || smallest > 1e-8 * std::max(largest, 1e-300);
}

void TreeElimination::solve(std::span<const double> b, std::span<double> x) {
  const size_t n = order_.size();
  for (size_t k = 0; k < n; ++k) work_[k] = b[size_t(order_[k])];
  for (size_t k = 0; k < n; ++k) {  // L y = b
    const double yk = work_[k];
    for (int e = entryStart_[k] + 1; e < entryStart_[k + 1]; ++e) work_[size_t(entryPosition_[size_t(e)])] -= L_[size_t(e)] * yk;
  }
  for (size_t k = 0; k < n; ++k) work_[k] /= L_[size_t(entryStart_[k])];  // D z = y
  for (size_t k = n; k-- > 0;) {  // L^T x = z
    double sum = work_[k];
    for (int e = entryStart_[k] + 1; e < entryStart_[k + 1]; ++e) sum -= L_[size_t(e)] * work_[size_t(entryPosition_[size_t(e)])];
    work_[k] = sum;
  }
  for (size_t k = 0; k < n; ++k) x[size_t(order_[k])] = work_[k];
}

}  // namespace tether
