#pragma once
// The exact rest shape of a chain of weightless rigid segments between two fixed points,
// with point weights at the nodes between them (a discrete catenary).
//
// At rest every segment carries the same horizontal tension H, and the vertical tension
// changes by the weight w_i across node i. With phi_k the angle of segment k above the
// horizontal and V_0 = H tan(phi_0) the vertical tension in the first segment,
//
//   tan(phi_k) = (V_0 + w_1 + ... + w_k) / H,
//
// and the ends pin two conditions: the segments span S horizontally and return to the
// height of the first point, sum_k L_k cos(phi_k) = S and sum_k L_k sin(phi_k) = 0.
// For a given H the second fixes V_0 (it is monotonic in V_0: bisection), and the
// horizontal reach then grows with H (bisection on log H).
//
// A plank pinned at both ends has the potential energy of a weightless segment with half
// its weight at each end, so the same shape holds the nodes of a bridge of planks.

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace tether::sandbox {

struct CatenaryShape {
  double horizontalTension = 0.0;
  std::vector<Eigen::Vector2d> nodes;  // from the first fixed point (0, 0) to the last (S, 0)
};

// weights[i]: the weight (N) at inner node i + 1; lengths: one more than weights.
inline CatenaryShape discreteCatenary(const std::vector<double>& weights, const std::vector<double>& lengths,
                                      double span) {
  auto tangent = [&](double H, double V0, size_t k) {
    double V = V0;
    for (size_t i = 0; i < k; ++i) V += weights[i];
    return V / H;
  };
  auto rise = [&](double H, double V0) {  // sum L_k sin(phi_k)
    double sum = 0.0, V = V0;
    for (size_t k = 0; k < lengths.size(); ++k) {
      if (k > 0) V += weights[k - 1];
      const double t = V / H;
      sum += lengths[k] * t / std::sqrt(1.0 + t * t);
    }
    return sum;
  };
  double total = 0.0;
  for (double w : weights) total += w;
  auto firstVertical = [&](double H) {  // the V_0 for which the chain ends level
    double lo = -total - 1.0, hi = 1.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (rise(H, mid) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  auto reach = [&](double H) {
    const double V0 = firstVertical(H);
    double sum = 0.0;
    for (size_t k = 0; k < lengths.size(); ++k) {
      const double t = tangent(H, V0, k);
      sum += lengths[k] / std::sqrt(1.0 + t * t);
    }
    return sum;
  };
  const double scale = std::max(total, 1e-300);
  double lo = 1e-12 * scale, hi = 1e12 * scale;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (reach(mid) < span ? lo : hi) = mid;
  }
  CatenaryShape shape;
  shape.horizontalTension = std::sqrt(lo * hi);
  const double V0 = firstVertical(shape.horizontalTension);
  shape.nodes.push_back(Eigen::Vector2d::Zero());
  for (size_t k = 0; k < lengths.size(); ++k) {
    const double t = tangent(shape.horizontalTension, V0, k);
    const double cosine = 1.0 / std::sqrt(1.0 + t * t);
    shape.nodes.push_back(shape.nodes.back() + lengths[k] * Eigen::Vector2d(cosine, t * cosine));
  }
  return shape;
}

}  // namespace tether::sandbox
