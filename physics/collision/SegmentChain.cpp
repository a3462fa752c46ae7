#include "physics/collision/SegmentChain.h"

namespace tether {

std::shared_ptr<const SegmentChain> SegmentChain::fromLoops(const std::vector<std::vector<Eigen::Vector2d>>& loops) {
  auto chain = std::make_shared<SegmentChain>();
  bool first = true;
  for (const auto& loop : loops) {
    const int n = int(loop.size());
    if (n < 3) continue;
    bool degenerate = false;
    for (int k = 0; k < n; ++k) degenerate = degenerate || loop[size_t(k)] == loop[size_t((k + 1) % n)];
    if (degenerate) continue;
    const int base = chain->segmentCount();
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d& a = loop[size_t(k)];
      const Eigen::Vector2d e = loop[size_t((k + 1) % n)] - a;
      chain->vertices.push_back(a);
      chain->nextVertex.push_back(base + (k + 1) % n);
      chain->previousVertex.push_back(base + (k + n - 1) % n);
      chain->normals.push_back(Eigen::Vector2d(e.y(), -e.x()).normalized());
      chain->low = first ? a : Eigen::Vector2d(chain->low.cwiseMin(a));
      chain->high = first ? a : Eigen::Vector2d(chain->high.cwiseMax(a));
      first = false;
    }
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d in = loop[size_t(k)] - loop[size_t((k + n - 1) % n)];
      const Eigen::Vector2d out = loop[size_t((k + 1) % n)] - loop[size_t(k)];
      chain->convex.push_back(in.x() * out.y() - in.y() * out.x() > 0.0 ? 1 : 0);
    }
    ++chain->loopCount;
  }
  return chain;
}

}  // namespace tether
