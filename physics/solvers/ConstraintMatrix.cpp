#include "physics/solvers/ConstraintMatrix.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace tether {

template <int D>
bool ConstraintMatrix<D>::updatePattern(std::span<const Row<D>> rows, std::span<const Body<D>> bodies) {
  const size_t n = rows.size();
  bool same = rowBodies_.size() == 2 * n;
  for (size_t r = 0; r < n && same; ++r) {
    const int a = bodies[size_t(rows[r].bodyA)].isStatic() ? -1 : rows[r].bodyA;
    const int b = bodies[size_t(rows[r].bodyB)].isStatic() ? -1 : rows[r].bodyB;
    same = rowBodies_[2 * r] == a && rowBodies_[2 * r + 1] == b;
  }
  if (same) return false;

  rowBodies_.resize(2 * n);
  std::vector<std::vector<int>> rowsOfBody(bodies.size());
  for (size_t r = 0; r < n; ++r) {
    const int a = bodies[size_t(rows[r].bodyA)].isStatic() ? -1 : rows[r].bodyA;
    const int b = bodies[size_t(rows[r].bodyB)].isStatic() ? -1 : rows[r].bodyB;
    rowBodies_[2 * r] = a;
    rowBodies_[2 * r + 1] = b;
    if (a >= 0) rowsOfBody[size_t(a)].push_back(int(r));
    if (b >= 0 && b != a) rowsOfBody[size_t(b)].push_back(int(r));
  }
  // Column j: its diagonal, then every later row sharing a moving body with it.
  columnStart_.assign(1, 0);
  rowIndex_.clear();
  diagonal_.resize(n);
  std::vector<int> column;
  for (size_t j = 0; j < n; ++j) {
    column.clear();
    for (int body : {rowBodies_[2 * j], rowBodies_[2 * j + 1]}) {
      if (body < 0) continue;
      for (int i : rowsOfBody[size_t(body)]) {
        if (i > int(j)) column.push_back(i);
      }
    }
    std::sort(column.begin(), column.end());
    column.erase(std::unique(column.begin(), column.end()), column.end());
    diagonal_[j] = int(rowIndex_.size());
    rowIndex_.push_back(int(j));
    rowIndex_.insert(rowIndex_.end(), column.begin(), column.end());
    columnStart_.push_back(int(rowIndex_.size()));
  }
  values_.assign(rowIndex_.size(), 0.0);
  // The terms of each entry, body by body.
  couplings_.clear();
  for (size_t body = 0; body < rowsOfBody.size(); ++body) {
    const std::vector<int>& list = rowsOfBody[body];
    for (int j : list) {
      for (int i : list) {
        if (i < j) continue;
        const auto first = rowIndex_.begin() + columnStart_[size_t(j)];
        const auto last = rowIndex_.begin() + columnStart_[size_t(j) + 1];
        const int entry = int((i == j ? first : std::lower_bound(first + 1, last, i)) - rowIndex_.begin());
        // A row with the same body on both sides (a degenerate joint) has a term per side.
        for (bool iOnA : {true, false}) {
          for (bool jOnA : {true, false}) {
            const int bodyOfI = iOnA ? rows[size_t(i)].bodyA : rows[size_t(i)].bodyB;
            const int bodyOfJ = jOnA ? rows[size_t(j)].bodyA : rows[size_t(j)].bodyB;
            if (bodyOfI == int(body) && bodyOfJ == int(body)) couplings_.push_back({entry, i, j, iOnA, jOnA});
          }
        }
      }
    }
  }
  findTreeOrder(rows, bodies);
  return true;
}

template <int D>
void ConstraintMatrix<D>::assemble(std::span<const Row<D>> rows) {
  std::fill(values_.begin(), values_.end(), 0.0);
  for (const Coupling& c : couplings_) values_[size_t(c.entry)] += rowCoupling<D>(rows[size_t(c.i)], c.iOnA, rows[size_t(c.j)], c.jOnA);
  // A soft row (spring): J v + b + gamma lambda = 0 puts gamma on K's diagonal.
  // Friction rows get a touch of it too (1e-6 of their own K): two contact points of the
  // same pair of bodies have friction rows with the same J, a K with no unique answer,
  // and the regularised solve shares the friction equally instead of picking opposite
  // extremes at the cone.
  for (size_t r = 0; r < rows.size(); ++r) {
    double& diagonal = values_[size_t(diagonal_[r])];
    if (rows[r].softness != 0.0) diagonal += rows[r].softness;
    if (rows[r].frictionNormalOffset != 0 && rows[r].effectiveMass > 0.0) diagonal += 1e-6 / rows[r].effectiveMass;
  }
}

template <int D>
void ConstraintMatrix<D>::multiply(std::span<const double> x, std::span<double> y) const {
  std::fill(y.begin(), y.end(), 0.0);
  for (size_t j = 0; j + 1 < columnStart_.size(); ++j) {
    const int begin = columnStart_[j];
    y[j] += values_[size_t(begin)] * x[j];
    for (int e = begin + 1; e < columnStart_[j + 1]; ++e) {
      const size_t i = size_t(rowIndex_[size_t(e)]);
      y[i] += values_[size_t(e)] * x[j];
      y[j] += values_[size_t(e)] * x[i];
    }
  }
}

// The rows' graph: moving bodies are its nodes; the rows that join the same two moving
// bodies are one edge between them; a row on one moving body (the other static) hangs
// from that body alone. When this graph is a forest, root each tree at a body and
// eliminate in post-order: a body's subtrees first (each child's own rows, then the
// rows joining it to this body), then the rows hanging from this body alone; the rows
// joining it to its parent come after, from the parent. When a row is eliminated, the
// rows still left that it shares a body with all act on one body (its parent), so they
// already share entries with each other: no fill (Baraff, "Linear-time dynamics using
// Lagrange multipliers", SIGGRAPH 1996, the same argument on K instead of the bigger
// matrix of bodies and rows).
template <int D>
void ConstraintMatrix<D>::findTreeOrder(std::span<const Row<D>> rows, std::span<const Body<D>> bodies) {
  treeOrder_.clear();
  const size_t n = rows.size();
  std::vector<int> isolated;
  std::vector<std::vector<int>> hanging(bodies.size());  // rows on one moving body
  std::vector<std::tuple<int, int, int>> joining;           // (smaller body, larger, row)
  for (size_t r = 0; r < n; ++r) {
    const int a = rowBodies_[2 * r], b = rowBodies_[2 * r + 1];
    if (a < 0 && b < 0) isolated.push_back(int(r));
    else if (a < 0 || b < 0 || a == b) hanging[size_t(std::max(a, b))].push_back(int(r));
    else joining.emplace_back(std::min(a, b), std::max(a, b), int(r));
  }
  std::sort(joining.begin(), joining.end());
  // Edges: the runs of joining rows with the same pair of bodies.
  struct Edge {
    int a, b, first, last;  // bodies; rows joining[first, last)
  };
  std::vector<Edge> edges;
  for (size_t k = 0; k < joining.size();) {
    size_t end = k;
    while (end < joining.size() && std::get<0>(joining[end]) == std::get<0>(joining[k]) &&
           std::get<1>(joining[end]) == std::get<1>(joining[k])) {
      ++end;
    }
    edges.push_back({std::get<0>(joining[k]), std::get<1>(joining[k]), int(k), int(end)});
    k = end;
  }
  // A forest? (union-find: an edge between bodies already connected closes a loop)
  std::vector<int> parent(bodies.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
    return x;
  };
  std::vector<std::vector<int>> edgesOfBody(bodies.size());
  for (size_t e = 0; e < edges.size(); ++e) {
    const int ra = root(edges[e].a), rb = root(edges[e].b);
    if (ra == rb) return;  // a loop: no tree order
    parent[size_t(ra)] = rb;
    edgesOfBody[size_t(edges[e].a)].push_back(int(e));
    edgesOfBody[size_t(edges[e].b)].push_back(int(e));
  }
  treeOrder_ = isolated;
  // Each tree is rooted at its centre (the middle of its longest path), and the subtrees
  // hanging from the centre are eliminated interleaved, a row of each in turn: rows of
  // different subtrees share no body, so consecutive eliminations do not wait for each
  // other (a chain's elimination is otherwise one long chain of dependent divisions),
  // and the order still has no fill.
  auto otherEnd = [&](int e, int body) { return edges[size_t(e)].a == body ? edges[size_t(e)].b : edges[size_t(e)].a; };
  std::vector<int> distance(bodies.size(), -1), towards(bodies.size(), -1), reached, queue;
  // The body farthest from `from` (breadth first), with each body's edge towards `from`.
  auto farthest = [&](int from) {
    for (int body : reached) distance[size_t(body)] = -1;
    reached.assign(1, from);
    queue.assign(1, from);
    distance[size_t(from)] = 0;
    towards[size_t(from)] = -1;
    int far = from;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int body = queue[q];
      if (distance[size_t(body)] > distance[size_t(far)]) far = body;
      for (int e : edgesOfBody[size_t(body)]) {
        const int next = otherEnd(e, body);
        if (distance[size_t(next)] >= 0) continue;
        distance[size_t(next)] = distance[size_t(body)] + 1;
        towards[size_t(next)] = e;
        queue.push_back(next);
        reached.push_back(next);
      }
    }
    return far;
  };
  // Post-order of the subtree below `top` (entered through parentEdge), then that edge's
  // rows; depth first without recursion (chains are long).
  struct Visit {
    int body, next, parentEdge;
  };
  std::vector<Visit> stack;
  auto subtreeOrder = [&](int top, int parentEdge, std::vector<int>& out) {
    stack.push_back({top, 0, parentEdge});
    while (!stack.empty()) {
      Visit& visit = stack.back();
      const std::vector<int>& list = edgesOfBody[size_t(visit.body)];
      if (visit.next < int(list.size())) {
        const int e = list[size_t(visit.next++)];
        if (e != visit.parentEdge) stack.push_back({otherEnd(e, visit.body), 0, e});
        continue;
      }
      for (int r : hanging[size_t(visit.body)]) out.push_back(r);
      const int up = visit.parentEdge;
      stack.pop_back();
      if (up >= 0) {
        for (int k = edges[size_t(up)].first; k < edges[size_t(up)].last; ++k) out.push_back(std::get<2>(joining[size_t(k)]));
      }
    }
  };
  std::vector<char> done(bodies.size(), 0);
  std::vector<std::vector<int>> branches;
  for (size_t start = 0; start < bodies.size(); ++start) {
    if (done[start] || (edgesOfBody[start].empty() && hanging[start].empty())) continue;
    const int end = farthest(farthest(int(start)));  // the longest path: end ... far
    for (int body : reached) done[size_t(body)] = 1;
    int centre = end;
    for (int step = 0; step < distance[size_t(end)] / 2; ++step) centre = otherEnd(towards[size_t(centre)], centre);
    branches.assign(edgesOfBody[size_t(centre)].size(), {});
    for (size_t k = 0; k < branches.size(); ++k) {
      const int e = edgesOfBody[size_t(centre)][k];
      subtreeOrder(otherEnd(e, centre), e, branches[k]);
    }
    for (size_t position = 0, left = 1; left > 0; ++position) {  // a row of each branch in turn
      left = 0;
      for (const std::vector<int>& branch : branches) {
        if (position < branch.size()) {
          treeOrder_.push_back(branch[position]);
          ++left;
        }
      }
    }
    for (int r : hanging[size_t(centre)]) treeOrder_.push_back(r);
  }
}

template class ConstraintMatrix<2>;
template class ConstraintMatrix<3>;

}  // namespace tether
