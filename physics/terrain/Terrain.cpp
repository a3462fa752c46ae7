#include "physics/terrain/Terrain.h"

#include <algorithm>
#include <cmath>

#include "physics/terrain/MarchingSquares.h"
#include "physics/terrain/OutlineSimplify.h"

namespace tether {

Terrain::Terrain(World<2>& world, TerrainBitmap bitmap, TerrainSettings settings)
    : bitmap_(std::move(bitmap)),
      original_(bitmap_),
      tolerance_(settings.simplifyTolerance >= 0.0 ? settings.simplifyTolerance : bitmap_.cellSize) {
  traceOutline();
  Body<2> ground;
  ground.name = settings.name;
  ground.shape = Shape<2>::segmentChain(outline_);
  ground.position = bitmap_.origin;
  ground.friction = settings.friction;
  ground.restitution = settings.restitution;
  ground.makeStatic();
  body_ = world.addBody(std::move(ground));
}

// Marching squares in cell units, simplified there (the tolerance in cells), then
// scaled to metres in the body's frame (whose origin is the bitmap's corner).
void Terrain::traceOutline() {
  std::vector<std::vector<Vec>> loops;
  for (const auto& traced : traceOutlines(bitmap_)) {
    std::vector<Vec> loop = simplifyLoop(traced, tolerance_ / bitmap_.cellSize);
    for (Vec& vertex : loop) vertex *= bitmap_.cellSize;
    if (!loop.empty()) loops.push_back(std::move(loop));
  }
  outline_ = SegmentChain::fromLoops(loops);
}

int Terrain::carve(World<2>& world, const Vec& centre, double radius) { return carveAt(world, centre, radius, world.time()); }

void Terrain::saveState(std::vector<double>& out) const {
  out.push_back(double(carved_.size()));
  for (const Crater& c : carved_) out.insert(out.end(), {c.centre.x(), c.centre.y(), c.radius, c.time});
}

void Terrain::restoreState(World<2>& world, std::span<const double> in) {
  const size_t craters = in.empty() || in[0] < 0.0 ? size_t(-1) : size_t(in[0]);
  if (craters == size_t(-1) || in.size() != 1 + 4 * craters) {
    throw std::invalid_argument("terrain: the saved state does not fit its craters");
  }
  bitmap_ = original_;
  carved_.clear();
  craters_ = 0;
  lastCrater_.reset();
  traceOutline();
  world.bodies()[size_t(body_)].shape = Shape<2>::segmentChain(outline_);
  for (size_t c = 0; c < craters; ++c) {
    carveAt(world, Vec(in[1 + 4 * c], in[2 + 4 * c]), in[3 + 4 * c], in[4 + 4 * c]);
  }
}

int Terrain::carveAt(World<2>& world, const Vec& centre, double radius, double time) {
  // Only the cells of the crater's bounding square can be in it.
  const Eigen::Vector2i low = bitmap_.cellAt(centre - Vec::Constant(radius));
  const Eigen::Vector2i high = bitmap_.cellAt(centre + Vec::Constant(radius));
  int removed = 0;
  for (int j = std::max(low.y(), 0); j <= std::min(high.y(), bitmap_.height - 1); ++j) {
    for (int i = std::max(low.x(), 0); i <= std::min(high.x(), bitmap_.width - 1); ++i) {
      if (bitmap_.isSolid(i, j) && (bitmap_.cellCentre(i, j) - centre).norm() <= radius) {
        bitmap_.setSolid(i, j, false);
        ++removed;
      }
    }
  }
  if (removed > 0) {
    traceOutline();
    world.bodies()[size_t(body_)].shape = Shape<2>::segmentChain(outline_);
    ++craters_;
    lastCrater_ = Crater{centre, radius, time};
    carved_.push_back(*lastCrater_);
  }
  return removed;
}

bool Terrain::groundNear(const Vec& point, double distance) const {
  const Eigen::Vector2i low = bitmap_.cellAt(point - Vec::Constant(distance));
  const Eigen::Vector2i high = bitmap_.cellAt(point + Vec::Constant(distance));
  for (int j = std::max(low.y(), 0); j <= std::min(high.y(), bitmap_.height - 1); ++j) {
    for (int i = std::max(low.x(), 0); i <= std::min(high.x(), bitmap_.width - 1); ++i) {
      if (bitmap_.isSolid(i, j) && (bitmap_.cellCentre(i, j) - point).norm() <= distance) return true;
    }
  }
  return false;
}

Terrain* findTerrain(const World<2>& world) {
  for (const auto& controller : world.controllers()) {
    if (auto* terrain = dynamic_cast<Terrain*>(controller.get())) return terrain;
  }
  return nullptr;
}

}  // namespace tether
