#include "physics/terrain/OutlineSimplify.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace tether {

namespace {

using Vec = Eigen::Vector2d;

// Distance from p to the segment ab.
double distanceToSegment(const Vec& p, const Vec& a, const Vec& b) {
  const Vec ab = b - a;
  const double lengthSquared = ab.squaredNorm();
  const double t = lengthSquared > 0.0 ? std::clamp((p - a).dot(ab) / lengthSquared, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// The signed angle the outline turns through at each vertex (left positive).
std::vector<double> turnsOf(const std::vector<Vec>& loop) {
  const size_t n = loop.size();
  std::vector<double> turns(n);
  for (size_t k = 0; k < n; ++k) {
    const Vec in = loop[k] - loop[(k + n - 1) % n], out = loop[(k + 1) % n] - loop[k];
    turns[k] = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
  }
  return turns;
}

}  // namespace

std::vector<Vec> simplifyLoop(const std::vector<Vec>& loop, double tolerance) {
  const size_t n = loop.size();
  if (n < 3) return {};
  constexpr double rightAngle = 0.5 * std::numbers::pi - 1e-9;
  const std::vector<double> turns = turnsOf(loop);
  std::vector<bool> keep(n, false);
  for (size_t k = 0; k < n; ++k) {
    const size_t next = (k + 1) % n;
    if (std::abs(turns[k]) >= rightAngle) keep[k] = true;
    const bool sameWay = turns[k] * turns[next] > 0.0;
    if (sameWay && std::abs(turns[k] + turns[next]) >= rightAngle && (loop[next] - loop[k]).norm() <= 1.0) {
      keep[k] = keep[next] = true;
    }
  }
  std::vector<size_t> corners;
  for (size_t k = 0; k < n; ++k) {
    if (keep[k]) corners.push_back(k);
  }
  if (corners.size() < 2) {
    size_t farthest = 0;
    for (size_t k = 1; k < n; ++k) {
      if ((loop[k] - loop[0]).squaredNorm() > (loop[farthest] - loop[0]).squaredNorm()) farthest = k;
    }
    corners = {0, farthest};
    keep[0] = keep[farthest] = true;
  }
  // Runs to examine, as (first, last) indices along the loop; last may pass n (it wraps
  // round to the first corner again).
  std::vector<std::pair<size_t, size_t>> runs;
  for (size_t c = 0; c < corners.size(); ++c) {
    const size_t first = corners[c];
    const size_t last = c + 1 < corners.size() ? corners[c + 1] : corners[0] + n;
    runs.push_back({first, last});
  }
  while (!runs.empty()) {
    const auto [first, last] = runs.back();
    runs.pop_back();
    double worst = 0.0;
    size_t worstIndex = first;
    for (size_t k = first + 1; k < last; ++k) {
      const double d = distanceToSegment(loop[k % n], loop[first % n], loop[last % n]);
      if (d > worst) worst = d, worstIndex = k;
    }
    if (worst > tolerance) {
      keep[worstIndex % n] = true;
      runs.push_back({worstIndex, last});
      runs.push_back({first, worstIndex});
    }
  }
  std::vector<Vec> simplified;
  for (size_t k = 0; k < n; ++k) {
    if (keep[k]) simplified.push_back(loop[k]);
  }
  if (simplified.size() < 3) return {};
  return simplified;
}

}  // namespace tether
